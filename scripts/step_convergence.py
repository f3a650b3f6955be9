#!/usr/bin/env python3
"""Compare the study's maxima at several communication steps.

Each argument is ``STEP=DIR`` where DIR holds a study's ``study.csv``; the
first one is the reference. Prints, per step, how many maxima lie more than
``--tol`` (relative) from the reference and the largest deviations, and a
Markdown table for docs/controllers.md.

    python3 scripts/step_convergence.py 0.25=/tmp/h025 0.5=/tmp/h05 1=/tmp/h1
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

from vdcs_crash.rules import rules

# The metric columns of study.csv (crates/vdcs-tools/src/study/table.rs, via `study --describe-json`).
MAXIMA = list(rules()["metric_columns"])

Key = tuple[str, str, str]


def load(folder: Path) -> dict[Key, dict[str, float]]:
    """The maxima of every run of a study, keyed by (scenario, case, speed)."""
    with open(folder / "study.csv", newline="") as f:
        return {
            (r["scenario"], r["case"], r["speed_kmh"]): {m: float(r[m]) for m in MAXIMA}
            for r in csv.DictReader(f)
        }


def deviations(
    ref: dict[Key, dict[str, float]], other: dict[Key, dict[str, float]]
) -> list[tuple[float, Key, str, float, float]]:
    """Relative deviation of every maximum from the reference (0 when both are 0)."""
    out = []
    for key, maxima in ref.items():
        for m, r in maxima.items():
            x = other[key][m]
            if r == 0.0 and x == 0.0:
                dev = 0.0
            else:
                dev = abs(x - r) / max(abs(r), 1e-300)
            out.append((dev, key, m, r, x))
    return out


def main() -> None:
    """Parse the arguments and print the comparison."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("studies", nargs="+", help="STEP_MS=DIR, the first is the reference")
    ap.add_argument("--tol", type=float, default=0.01, help="relative tolerance (default 0.01)")
    ap.add_argument("--worst", type=int, default=5, help="largest deviations listed per step")
    args = ap.parse_args()
    pairs = [s.split("=", 1) for s in args.studies]
    ref_step, ref_dir = pairs[0]
    ref = load(Path(ref_dir))
    total = sum(len(v) for v in ref.values())
    print(f"| step, ms | maxima more than {100 * args.tol:g} % from {ref_step} ms | largest deviation |")
    print("| --- | --- | --- |")
    details = []
    for step, folder in pairs[1:]:
        devs = sorted(deviations(ref, load(Path(folder))), reverse=True)
        n_out = sum(1 for d in devs if d[0] > args.tol)
        dev, key, m, r, x = devs[0]
        print(
            f"| {step} | {n_out} of {total} | {100 * dev:.2f} % "
            f"({'/'.join(key)} km/h {m}: {r:.4g} -> {x:.4g}) |"
        )
        details.append((step, devs[: args.worst]))
    for step, worst in details:
        print(f"\n{step} ms, largest deviations:")
        for dev, key, m, r, x in worst:
            print(f"  {100 * dev:6.2f} %  {'/'.join(key):30s} {m:22s} {r:.6g} -> {x:.6g}")


if __name__ == "__main__":
    main()
