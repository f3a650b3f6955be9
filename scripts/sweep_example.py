#!/usr/bin/env python3
"""The worked example of docs/sweeps.md: sensitivity of the maximum pitch and the maximum yaw
to the under-pitch target angle and the rail stiffness, ABS + under-pitch at 70 km/h, full and
offset frontal (5 x 3 x 2 = 30 coupled runs), and its figure.

    python scripts/sweep_example.py                     # all local cores
    python scripts/sweep_example.py --scheduler tcp://host:8786

Writes the table to results/sweep_example.csv (resumable like any sweep) and the figure to
docs/img/sweep_underpitch_rails.png.
"""

import argparse
import os
import sys

from vdcs_crash import sweep as vs

HERE = os.path.dirname(os.path.abspath(__file__))

TARGETS_DEG = [0.0, 1.0, 2.0, 3.0, 4.0]
RAIL_SCALES = [0.8, 1.0, 1.25]


def points():
    return vs.grid({"scenario": ["full", "offset"], "rail_scale": RAIL_SCALES,
                    "under_pitch_target_deg": TARGETS_DEG}, base={"case": "under_pitch", "speed_kmh": 70.0})


def figure(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [("full", "max_pitch_deg", "full frontal: max pitch [deg]"),
              ("offset", "max_pitch_deg", "offset frontal: max pitch [deg]"),
              ("offset", "max_yaw_deg", "offset frontal: max yaw [deg]")]
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4))
    for ax, (scenario, col, title) in zip(axes, panels):
        for scale, style in zip(RAIL_SCALES, ["o--", "s-", "^:"]):
            pts = sorted((r["under_pitch_target_deg"], r[col]) for r in rows
                         if r["scenario"] == scenario and r["rail_scale"] == scale and not r["error"])
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label="rails x %g" % scale)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("under-pitch target [deg nose up]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("ABS + under-pitch at 70 km/h: sensitivity to the target angle and the rail stiffness",
                 fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=80)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmus", default=os.path.join(HERE, "..", "fmus"))
    ap.add_argument("--out", default=os.path.join(HERE, "..", "results", "sweep_example.csv"))
    ap.add_argument("--png", default=os.path.join(HERE, "..", "docs", "img", "sweep_underpitch_rails.png"))
    ap.add_argument("--workers", type=int)
    ap.add_argument("--scheduler")
    a = ap.parse_args(argv)
    rows = vs.run_sweep(points(), a.fmus, a.out, workers=a.workers, scheduler=a.scheduler)
    print("wrote", figure(rows, a.png))
    print("%-7s %-6s %-6s %10s %10s %10s" % ("", "rails", "target", "pitch", "yaw", "crush"))
    for r in rows:
        print("%-7s %-6g %-6g %10.3f %10.3f %10.3f %s" % (r["scenario"], r["rail_scale"], r["under_pitch_target_deg"],
                                                           num(r["max_pitch_deg"]), num(r["max_yaw_deg"]),
                                                           num(r["max_deformation_m"]), r["error"]))
    return 1 if any(r["error"] for r in rows) else 0


def num(x):
    return float("nan") if x is None else x


if __name__ == "__main__":
    sys.exit(main())
