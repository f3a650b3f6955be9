"""Run one of the study's SSP files (results/ssp/<case>.ssp) with fmpy's SSP runner.

What fmpy's `fmpy.ssp.simulation.simulate_ssp` (fmpy 0.3) cannot do, and
what this module does about it:

- It ignores the file's ParameterBindings: run as is, every FMU keeps its
  defaults (the plant's v0, d0 are a free-rolling car's, so a braked case
  never reaches the barrier) and nothing says so. `parameter_set` reads the bindings the study wrote and passes them as
  fmpy's parameter set; `simulate` raises if the car never reached the
  barrier.
- It starts every connector at 0, so in its first step every input is 0,
  where the study's master feeds the first step with the outputs after
  initialization. The SSP files of a study run with `--zero-first-inputs`
  (v0 and d0 solved for that convention) are reproduced to 1e-9; those of
  the default study are not (its under-pitch cell at 70 km/h moves by a few
  per cent, the ABS having started one step late). For the default study's
  own cells from Python use vdcs_crash.fmpy_master (vdcs-fmpy-study).
- It runs a fixed time (no rest rule): give a `stop_time` after the maxima
  (the maxima are running maxima kept by the plant, so any later end gives
  the same), as the study's `--t-end` does.

    python -m vdcs_crash.ssp results/ssp/under_pitch.ssp --stop-time 3.0

tests/python/test_ssp.py runs every case's SSP through `simulate` and
compares with the study's master.
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

# study.csv's maxima and the plant outputs they come from, with their factor
MAXIMA = {"max_deformation_m": ("plant.max_crush", 1.0), "max_deceleration_g": ("plant.max_decel_g", 1.0),
          "max_pitch_deg": ("plant.max_pitch", 180.0 / math.pi),
          "max_pitch_acc_deg_s2": ("plant.max_pitch_acc", 180.0 / math.pi)}


def parameter_set(ssp: str) -> ParameterSet:
    """The parameter values the study wrote into the .ssd, as fmpy's parameter set."""
    ssd = read_ssd(ssp, validate=True)
    written = []
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for ps in b.parameterValues:
                written += [Parameter(name=c.name + "." + p.name, type=p.type, value=p.value) for p in ps.parameters]
    if not written:
        raise ValueError(f"{ssp}: no parameter values in its ParameterBindings")
    return ParameterSet(name="study", parameters=written)


def simulate(ssp: str, stop_time: float, step: float = 1e-3) -> np.ndarray:
    """simulate_ssp with the file's own parameters, stepping `step` until `stop_time`.

    Stops half a step early, since fmpy loops while its accumulated time is
    below stop_time. Raises RuntimeError when the car never reached the
    barrier (no crush by the end)."""
    res: np.ndarray = simulate_ssp(ssp, stop_time=stop_time - step / 2, step_size=step,
                                   parameter_set=parameter_set(ssp))
    if not res["plant.max_crush"][-1] > 0.0:
        raise RuntimeError(f"{ssp}: the car did not reach the barrier by t = {stop_time} s")
    return res


def maxima(res: np.ndarray) -> dict[str, float]:
    """The run's maxima in study.csv's columns and units."""
    return {col: abs(float(res[var][-1])) * f for col, (var, f) in MAXIMA.items()}


def main(argv: list[str]) -> int:
    """Command line: run one SSP file, print its maxima."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ssp")
    ap.add_argument("--stop-time", type=float, default=3.0)
    ap.add_argument("--step", type=float, default=1e-3)
    a = ap.parse_args(argv)
    try:
        res = simulate(a.ssp, a.stop_time, a.step)
    except (RuntimeError, ValueError, OSError) as e:
        print(f"ssp_fmpy: {e}", file=sys.stderr)
        return 1
    for k, v in maxima(res).items():
        print(f"{k} {v:.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
