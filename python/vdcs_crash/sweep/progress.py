"""The progress bar of a sweep."""

from __future__ import annotations

import sys
import time
from typing import Any

from .table import ERROR


# ---- progress ----
class Progress:
    """Points done, points per second and the time left: tqdm's bar when it is installed, else a
    one-line counter. It counts rows as they come back, so it is the same on a cluster."""

    def __init__(self, total: int, enabled: bool = True) -> None:
        self.total, self.n, self.failed, self.t0 = total, 0, 0, time.perf_counter()
        self.bar = None
        self.enabled = enabled
        if enabled:
            try:
                from tqdm import tqdm
                self.bar = tqdm(total=total, unit="pt", dynamic_ncols=True)
            except ImportError:
                pass

    def update(self, row: dict[str, Any]) -> None:
        self.n += 1
        self.failed += bool(row.get(ERROR))
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.update(1)
            if self.failed:
                self.bar.set_postfix(failed=self.failed)
        else:
            rate = self.n / max(time.perf_counter() - self.t0, 1e-9)
            end = "\n" if self.n == self.total else ""
            left = (self.total - self.n) / rate
            sys.stderr.write("\r%d/%d points, %.2f points/s, %.0f s left, %d failed"
                             % (self.n, self.total, rate, left, self.failed) + end)
            sys.stderr.flush()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


