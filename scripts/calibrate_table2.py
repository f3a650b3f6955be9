#!/usr/bin/env python3
"""Joint fit of the rails against all 80 cells of the paper's Table 2.

Runs the full-frontal study through the packed FMUs (``study --scenarios
full``) with ``--set`` overrides, reads its study.csv and minimises a cost
over the 80 cells (crush and deceleration 3 %, maximum pitch and pitch
acceleration 10 %; a cell inside counts a tenth of its squared error in
tolerances, a cell outside counts its squared error capped at 9, so that a
cell the equations cannot reach does not steer the rest) with a plain
Nelder-Mead over the parameters named on the command line::

    python scripts/calibrate_table2.py e1=0.135:0.05:0.25 e2=0.316:0.2:0.45 \
        rail_lower_k3=49700:30000:90000 --iterations 40

Each parameter is ``name=start:low:high``. It prints every evaluation and
the best set; nothing is written outside a temporary folder.
"""
from __future__ import annotations

import argparse
import csv
import subprocess
import sys
import tempfile
from pathlib import Path

# The paper's Table 2: metric column -> case -> values at 25, 40, 55, 70, 85 km/h.
TABLE2 = {
    "max_deformation_m": {
        "free_rolling": [0.2422, 0.4388, 0.6309, 0.8491, 1.0895],
        "abs": [0.2306, 0.4258, 0.6187, 0.8397, 1.0798],
        "anti_pitch": [0.2309, 0.4248, 0.6181, 0.8381, 1.0798],
        "under_pitch": [0.2309, 0.4247, 0.6177, 0.8368, 1.0777],
    },
    "max_deceleration_g": {
        "free_rolling": [16.5988, 25.5868, 31.8283, 36.0064, 39.7748],
        "abs": [17.2676, 25.4312, 31.5362, 35.7414, 39.6217],
        "anti_pitch": [17.3548, 25.8653, 31.5831, 35.8, 39.6868],
        "under_pitch": [17.3548, 25.9496, 31.6441, 35.8297, 39.7053],
    },
    "max_pitch_deg": {
        "free_rolling": [3.562, 6.5493, 9.6528, 12.8438, 16.3658],
        "abs": [5.7222, 10.2092, 15.426, 20.5462, 26.2699],
        "anti_pitch": [2.7121, 5.2219, 7.6425, 10.0766, 12.904],
        "under_pitch": [1.0553, 2.147, 2.9148, 3.2913, 3.5714],
    },
    "max_pitch_acc_deg_s2": {
        "free_rolling": [842.193, 1645.342, 1907.999, 2166.181, 2505.821],
        "abs": [1127.298, 2026.855, 2376.793, 3275.938, 3950.203],
        "anti_pitch": [851.602, 1439.692, 1599.415, 1755.704, 2111.722],
        "under_pitch": [417.494, 940.9045, 992.9309, 1002.639, 1009.241],
    },
}
SPEEDS = [25, 40, 55, 70, 85]
TOLERANCE = {"max_deformation_m": 0.03, "max_deceleration_g": 0.03}


def study_rows(study: Path, sets: dict[str, float]) -> dict[tuple[str, int], dict[str, float]]:
    """Run the full-frontal study with the overrides; rows by (case, speed)."""
    with tempfile.TemporaryDirectory() as out:
        cmd = [str(study), "--scenarios", "full", "--no-figures", "--no-ssp",
               "--no-animations", "--out", out]
        for name, value in sets.items():
            cmd += ["--set", f"plant.{name}={value!r}"]
        subprocess.run(cmd, check=True, capture_output=True)
        with open(Path(out) / "study.csv") as f:
            return {(r["case"], round(float(r["speed_kmh"]))): {k: float(v) for k, v in r.items()
                    if k in TABLE2} for r in csv.DictReader(f)}


def cost(rows: dict[tuple[str, int], dict[str, float]]) -> tuple[float, int]:
    """The fit cost and the number of cells inside their tolerance."""
    total, inside = 0.0, 0
    for metric, cases in TABLE2.items():
        for case, paper in cases.items():
            for v, p in zip(SPEEDS, paper):
                e = (rows[(case, v)][metric] / p - 1.0) / TOLERANCE.get(metric, 0.10)
                inside += abs(e) <= 1.0
                total += 0.1 * e * e if abs(e) <= 1.0 else min(e * e, 9.0)
    return total, inside


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("params", nargs="+", help="name=start:low:high")
    ap.add_argument("--iterations", type=int, default=30)
    ap.add_argument("--study", default="target/release/study")
    a = ap.parse_args()
    names, lo, hi, x0 = [], [], [], []
    for spec in a.params:
        name, rng = spec.split("=")
        s, l, h = (float(t) for t in rng.split(":"))
        names.append(name)
        lo.append(l)
        hi.append(h)
        x0.append((s - l) / (h - l))

    def f(u: list[float]) -> float:
        vals = {n: lo[i] + min(max(u[i], 0.0), 1.0) * (hi[i] - lo[i]) for i, n in enumerate(names)}
        c, inside = cost(study_rows(Path(a.study), vals))
        print(f"cost {c:8.3f} inside {inside}/80 at "
              + " ".join(f"{k}={v:.6g}" for k, v in vals.items()), flush=True)
        return c

    n = len(x0)
    simplex = [(x0, f(x0))]
    for j in range(n):
        x = list(x0)
        x[j] += -0.1 if x[j] > 0.5 else 0.1
        simplex.append((x, f(x)))
    for _ in range(a.iterations):
        simplex.sort(key=lambda s: s[1])
        cen = [sum(s[0][j] for s in simplex[:n]) / n for j in range(n)]
        worst = simplex[n]
        along = lambda t: [cen[j] + t * (worst[0][j] - cen[j]) for j in range(n)]  # noqa: E731
        xr = along(-1.0)
        cr = f(xr)
        if cr < simplex[0][1]:
            xe = along(-2.0)
            ce = f(xe)
            simplex[n] = (xe, ce) if ce < cr else (xr, cr)
        elif cr < simplex[n - 1][1]:
            simplex[n] = (xr, cr)
        else:
            xc = along(0.5)
            cc = f(xc)
            if cc < worst[1]:
                simplex[n] = (xc, cc)
            else:
                best = simplex[0][0]
                simplex = [simplex[0]] + [
                    ([best[j] + 0.5 * (s[0][j] - best[j]) for j in range(n)], 0.0)
                    for s in simplex[1:]]
                simplex = [simplex[0]] + [(s[0], f(s[0])) for s in simplex[1:]]
    simplex.sort(key=lambda s: s[1])
    print("best:", " ".join(f"{nm}={lo[i] + min(max(simplex[0][0][i], 0), 1) * (hi[i] - lo[i]):.6g}"
                            for i, nm in enumerate(names)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
