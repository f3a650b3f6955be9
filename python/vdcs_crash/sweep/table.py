"""The results table: one CSV row per point, appended as the points finish, resumable; Parquet beside it."""

from __future__ import annotations

import csv
import io
import os
import sys
import tempfile
import time
from typing import Any, Optional

from .. import fmpy_master as fs
from .points import CASE, SCENARIO

# ---- the table ----
KEY, ERROR = "key", "error"
RESULT_COLUMNS = fs.STUDY_COLUMNS + ["v0", "d0", "solver_evaluations", "impact_time", "impact_speed",
                                     "end_time", "came_to_rest"]
INFO_COLUMNS = [ERROR, "seconds", "cpu_seconds", "solve_seconds", "worker", "fmus", "engine"]
# Columns a results file of an older version may lack: it resumes, without them.
LATER_COLUMNS = {"engine"}

# ---- the results file ----
def columns(points: list[dict[str, Any]]) -> list[str]:
    params = []
    for p in points:
        for k in p:
            if k not in params:
                params.append(k)
    return [KEY] + params + RESULT_COLUMNS + INFO_COLUMNS


def _cell(x: Any) -> str:
    if x is None:
        return ""
    if isinstance(x, float):
        return repr(x)  # round-trips: the table holds every digit the run computed
    return str(x)


def _typed(col: str, text: str) -> Any:
    if col in (KEY, ERROR, SCENARIO, CASE, "worker", "fmus", "engine"):
        return text
    if text == "":
        return None
    if col == "came_to_rest":
        return text == "True"
    if col == "solver_evaluations":
        return int(text)
    try:
        return float(text)
    except ValueError:
        return text


def read_table(path: str) -> tuple[Optional[list[str]], list[dict[str, Any]]]:
    """(header, rows as typed dicts) of a results file; a torn last line (a sweep killed while
    writing it) is dropped."""
    if not os.path.exists(path):
        return None, []
    with open(path, newline="") as f:
        text = f.read()
    if text and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    r = csv.reader(io.StringIO(text))
    header = next(r, None)
    rows = []
    for cells in r:
        if header and len(cells) == len(header):
            rows.append({c: _typed(c, x) for c, x in zip(header, cells)})
    return header, rows


class TableError(ValueError):
    """An --out the sweep must not write: not a results table of ours, not a regular file, or
    held by another sweep."""


def _lock(fd: int, path: str) -> None:
    """An exclusive lock on the open table (released when the sweep closes it): a second sweep
    into the same file is refused instead of rewriting the first one's rows."""
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        raise TableError("%s is being written by another sweep: wait for it to end or choose "
                         "another --out" % path) from None


def check_table_path(path: str) -> None:
    """Refuse, before any work, an --out that exists and is not a regular file (a device, a
    folder, a symbolic link) or not a results table of ours (its first line is not a header
    starting with `key` and holding the metric columns). An empty file is taken as a new table."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    import stat
    if not stat.S_ISREG(st.st_mode):
        what = "a symbolic link" if stat.S_ISLNK(st.st_mode) else "not a regular file"
        raise TableError("%s is %s: --out must be a results table (a CSV file) of vdcs_sweep"
                         % (path, what))
    if st.st_size == 0:
        return
    with open(path, "rb") as f:
        first = f.read(64 * 1024)
    line, nl, _ = first.partition(b"\n")
    try:
        header = next(csv.reader([line.decode("utf-8").rstrip("\r")]))
    except (UnicodeDecodeError, StopIteration, csv.Error):
        header = []
    if not nl or not header or header[0] != KEY or not set(RESULT_COLUMNS) <= set(header):
        raise TableError("%s exists and is not a results table of vdcs_sweep (its first line is "
                         "not our header): choose another --out" % path)


class Table:
    """The results file, appended one row at a time (flushed: a killed sweep loses at most
    the row being written). Refuses a file that is not ours (`check_table_path`) and holds an
    exclusive lock on it until `close`, so two sweeps cannot share one --out."""

    def __init__(self, path: str, cols: list[str]) -> None:
        self.path, self.cols = path, cols
        check_table_path(path)
        d = os.path.dirname(os.path.abspath(path))
        os.makedirs(d, exist_ok=True)
        self.f = self._open_locked(path)
        header, self.rows = read_table(path)
        if header is not None and header != cols:
            if not set(header) <= set(cols) <= set(header) | LATER_COLUMNS:
                self.f.close()
                raise TableError("%s holds another sweep (columns %s); choose another --out"
                                 % (path, ",".join(header)))
            self.cols = header
        data = self.f.read()
        if header is None:
            self.f.seek(0)
            self.f.truncate()
            buf = io.StringIO()
            csv.writer(buf).writerow(self.cols)
            self.f.write(buf.getvalue().encode())
        elif data and not data.endswith(b"\n"):  # drop a torn last line before appending after it
            self.f.truncate(data.rfind(b"\n") + 1)
        self.f.seek(0, os.SEEK_END)
        self.f.flush()
        self.text = io.TextIOWrapper(self.f, encoding="utf-8", newline="", write_through=True)
        self.w = csv.writer(self.text)

    @staticmethod
    def _open_locked(path: str) -> Any:
        """The table opened for update and locked; the lock is on the file the path names now
        (retried if another sweep replaced it meanwhile)."""
        for _ in range(10):
            fd = os.open(path, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o644)
            try:
                _lock(fd, path)
                if os.stat(path).st_ino == os.fstat(fd).st_ino:
                    return os.fdopen(fd, "rb+", buffering=0)
            except BaseException:
                os.close(fd)
                raise
            os.close(fd)
        raise TableError("%s keeps being replaced by another process: choose another --out" % path)

    def append(self, row: dict[str, Any]) -> None:
        self.w.writerow([_cell(row.get(c)) for c in self.cols])
        self.text.flush()
        self.rows.append({c: _typed(c, _cell(row.get(c))) for c in self.cols})
        self.appended = getattr(self, "appended", 0) + 1
        # For the interruption test (tests/python/test_sweep.py): stop for good, deterministically,
        # once that many rows are on disk, and say so, so that the test kills the sweep there.
        if os.environ.get("VDCS_SWEEP_PAUSE_AFTER_ROWS") == str(self.appended):
            sys.stderr.write("sweep: paused after %d rows (VDCS_SWEEP_PAUSE_AFTER_ROWS)\n" % self.appended)
            sys.stderr.flush()
            while True:
                time.sleep(3600)

    def close(self) -> None:
        """Close the file and release the lock."""
        try:
            self.text.close()
        except ValueError:  # already closed
            pass

    def finish(self, keys: list[str]) -> list[dict[str, Any]]:
        """Rewrite the file with one row per point (the last one written), in `keys` order;
        rows of other keys (an earlier sweep into the same file) follow. Written to a temporary
        file beside it and moved over it while the lock is held."""
        last = {}
        for r in self.rows:
            last[r[KEY]] = r
        order = [k for k in keys if k in last] + [k for k in last if k not in set(keys)]
        fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(self.path) + ".",
                                   dir=os.path.dirname(os.path.abspath(self.path)))
        try:
            with os.fdopen(fd, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(self.cols)
                for k in order:
                    w.writerow([_cell(last[k].get(c)) for c in self.cols])
            os.chmod(tmp, 0o644)
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
        return [last[k] for k in order]


def write_parquet(csv_path: str, rows: list[dict[str, Any]], cols: list[str]) -> Optional[str]:
    """Parquet beside the CSV when pyarrow is installed; returns its path or None."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return None
    data = {c: [r.get(c) for r in rows] for c in cols}
    out = parquet_path(csv_path)
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(out) + ".", dir=os.path.dirname(os.path.abspath(out)))
    os.close(fd)
    try:
        pq.write_table(pa.table(data), tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return out


def parquet_path(csv_path: str) -> str:
    """The Parquet copy of a results table: beside it, `.parquet` for its extension."""
    return os.path.splitext(csv_path)[0] + ".parquet"


def check_parquet_path(csv_path: str) -> None:
    """Refuse a Parquet file beside the table (that the sweep would replace) that is not a regular
    file or not a results table of ours; nothing to check without pyarrow (none is written)."""
    path = parquet_path(csv_path)
    try:
        import pyarrow.parquet as pq
    except ImportError:
        return
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    import stat
    ours = False
    if stat.S_ISREG(st.st_mode):
        try:
            names = set(pq.read_schema(path).names)
            ours = KEY in names and set(RESULT_COLUMNS) <= names
        except Exception:  # not Parquet at all
            ours = False
    if not ours:
        raise TableError("%s exists and is not the Parquet copy of a results table of vdcs_sweep (the sweep "
                         "writes one beside %s): move it away or choose another --out"
                         % (path, os.path.basename(csv_path)))


