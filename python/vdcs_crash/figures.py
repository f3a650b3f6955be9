"""Figures of the study (they need the [plot] extra, matplotlib).

- `pitch_peak`: the figure of docs/controllers.md section 7: pitch acceleration over the crash
  for the four VDCS cases at one speed (left), beside the upper and lower rails' forces and the
  pitch moments of the rails and of the active suspension (right):

      cargo run --release --quiet --bin study -- --out /tmp/pp --scenarios full --speeds 25,70 \\
          --threads 1 --no-figures --no-ssp
      cargo run --release --example pitch_peak -- /tmp/pp/runs.csv /tmp/pp/peak.csv
      python -m vdcs_crash.figures /tmp/pp/peak.csv docs/img/pitch_acc_70kmh.png --speed 70

- `convergence`: an optimization's objective per trial and the best feasible so far
  (`vdcs-optimize --plot`).
"""

from __future__ import annotations

import argparse
import csv
import math
from collections import defaultdict
from typing import Any, Sequence

from . import extras
from .rules import rules

# The study's cases and their legend labels (crates/vdcs-tools/src/study/cases.rs, via `study --describe-json`).
CASES = [c["name"] for c in rules()["cases"]]
LABELS = {c["name"]: c["label"] for c in rules()["cases"]}


def read(path: str, speed: float) -> dict[str, dict[str, list[float]]]:
    """The history CSV of examples/pitch_peak.rs, one speed, as columns per case."""
    out: dict[str, dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if float(row["speed_kmh"]) != speed:
                continue
            for k, v in row.items():
                if k not in ("case", "speed_kmh"):
                    out[row["case"]][k].append(float(v))
    if not out:
        raise SystemExit(f"{path}: no rows at {speed} km/h")
    return out


def figure(data: dict[str, dict[str, list[float]]], png: str, speed: float) -> None:
    """Draw the two panels and write the PNG."""
    plt = _pyplot("the pitch-peak figure")
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2), sharex=True)
    for case in CASES:
        if case not in data:
            continue
        d = data[case]
        line, = a.plot(d["t_ms"], d["pitch_acc_deg_s2"], label=LABELS[case])
        b.plot(d["t_ms"], d["rail_upper_kN"], color=line.get_color(), lw=1.0)
        b.plot(d["t_ms"], d["rail_lower_kN"], color=line.get_color(), lw=1.0, ls="--")
        b.plot(d["t_ms"], d["m_rail_kNm"], color=line.get_color(), lw=2.0, ls=":")
    a.axhline(0, color="k", lw=0.5)
    a.set_xlabel("time after first contact (ms)")
    a.set_ylabel("pitch acceleration (deg/s$^2$, + nose down)")
    a.set_title(f"full frontal, {speed:g} km/h")
    a.legend(fontsize=8)
    b.set_xlabel("time after first contact (ms)")
    b.set_ylabel("kN (rails' force), kN m (rails' pitch moment)")
    b.set_title("upper rails (solid), lower rails (dashed), rails' moment (dotted)")
    b.title.set_fontsize(9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def _pyplot(feature: str) -> Any:
    """matplotlib.pyplot on the Agg backend, or MissingExtra naming the [plot] extra."""
    matplotlib = extras.need("matplotlib", "plot", feature)
    matplotlib.use("Agg")
    return extras.need("matplotlib.pyplot", "plot", feature)


def convergence(trials: Sequence[Any], path: str, title: str = "") -> str:
    """Objective of every complete Optuna trial (crosses: infeasible, a constraint > 0) and the
    best feasible so far, as a PNG at `path`."""
    plt = _pyplot("the convergence plot")
    feasible = [all(c <= 0.0 for c in t.user_attrs.get("constraints", [])) for t in trials]
    best, line = math.inf, []
    for t, ok in zip(trials, feasible):
        if ok:
            best = min(best, t.value)
        line.append(best if math.isfinite(best) else float("nan"))
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot([t.number for t, ok in zip(trials, feasible) if ok], [t.value for t, ok in zip(trials, feasible) if ok],
            "o", ms=4, color="tab:blue", label="trial (feasible)")
    ax.plot([t.number for t, ok in zip(trials, feasible) if not ok],
            [t.value for t, ok in zip(trials, feasible) if not ok], "x", ms=5, color="tab:red",
            label="trial (constraint violated)")
    ax.step([t.number for t in trials], line, where="post", color="k", label="best feasible so far")
    ax.set_xlabel("trial")
    ax.set_ylabel("objective")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main() -> None:
    """Command line: history CSV, output PNG, speed."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("history")
    ap.add_argument("png")
    ap.add_argument("--speed", type=float, default=70.0)
    a = ap.parse_args()
    try:
        figure(read(a.history, a.speed), a.png, a.speed)
    except extras.MissingExtra as e:
        raise SystemExit(str(e)) from None
    print("wrote", a.png)


if __name__ == "__main__":
    main()
