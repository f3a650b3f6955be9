"""A sweep's points: their keys, the run settings, and from a point to the FMU parameters."""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
from collections.abc import Mapping
from typing import Any, Optional

from .. import fmpy_master as fs
from .. import rules as study_rules

# A point: its scenario, case, speed_kmh and parameters by name.
Point = dict[str, Any]

# ---- points ----
SCENARIO, CASE, SPEED = "scenario", "case", "speed_kmh"
# The convenience knobs: one number that sets several FMU parameters. Their members (which FMU
# variables) come from the study's rules (`families` of `study --describe-json`); the rule of each
# (scale the start values; a fixed target) is below, in _rail_scale and _under_pitch_target.
RAIL_SCALE, UNDER_PITCH_TARGET = "rail_scale", "under_pitch_target_deg"
CONVENIENCE = (RAIL_SCALE, UNDER_PITCH_TARGET)
DEFAULT_POINT = {SCENARIO: "full", CASE: "under_pitch", SPEED: 70.0}
# The FMUs' model identifiers and the study's component names.
COMPONENTS = {os.path.splitext(f)[0]: c for f, c in ((fs.PLANT_FMU, fs.PLANT), (fs.ABS_FMU, fs.ABS),
                                                      (fs.SUSPENSION_FMU, fs.SUSPENSION))}
COMPONENTS.update({c: c for c in (fs.PLANT, fs.ABS, fs.SUSPENSION)})
# Set by the study for every run; a sweep over them would be overwritten or break the solve.
RESERVED = {(fs.PLANT, fs.P_SCENARIO), (fs.PLANT, fs.P_V0), (fs.PLANT, fs.P_D0),
            (fs.SUSPENSION, fs.AS_MODE), (fs.SUSPENSION, fs.AS_IMPACT_SPEED)}


def _normal(key: str, value: Any) -> Any:
    """Numbers as floats (70 and 70.0 are the same point), names as strings."""
    if key in (SCENARIO, CASE):
        return str(value)
    return float(value)


def normalise(point: Mapping[str, Any]) -> Point:
    """A point with the defaults filled in and its values in canonical types."""
    p: Point = dict(DEFAULT_POINT)
    p.update(point)
    return {k: _normal(k, v) for k, v in p.items()}


def grid(axes: dict[str, Any], base: Optional[Point] = None) -> list[Point]:
    """Cartesian product of `axes` {name: [values]} (first axis slowest), on top of `base`."""
    names = list(axes)
    out = []
    for values in itertools.product(*(list(axes[n]) for n in names)):
        p = dict(base or {})
        p.update(zip(names, values))
        out.append(normalise(p))
    return out


def latin_hypercube(ranges: dict[str, Any], n: int, seed: int = 0, base: Optional[Point] = None) -> list[Point]:
    """n points, Latin hypercube over `ranges` {name: (low, high)}: each range is cut into n
    equal strata and every stratum of every parameter holds exactly one point (uniform
    within it); the pairing between parameters is a random permutation (numpy, `seed`)."""
    import numpy as np
    rng = np.random.default_rng(seed)
    names = list(ranges)
    cols = {}
    for name in names:
        lo, hi = (float(x) for x in ranges[name])
        u = (rng.permutation(n) + rng.random(n)) / n
        cols[name] = lo + u * (hi - lo)
    out = []
    for i in range(n):
        p = dict(base or {})
        p.update({name: float(cols[name][i]) for name in names})
        out.append(normalise(p))
    return out


def point_key(point: Point, settings: dict[str, Any]) -> str:
    """Identity of a point's result: its parameters and the run settings (not the FMUs, not the
    wall-time limit, which does not change what a finished point computes)."""
    kept = {k: v for k, v in settings.items() if k != WALL}
    text = json.dumps({"point": normalise(point), "settings": kept}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


# The per-point wall-time limit's key in the settings (`--point-timeout`).
WALL = "wall_s"
# The Rust engine's bounds on the settings (crates/vdcs-tools/src/study/run.rs check_settings) and its
# default wall-time limit per point, from the study's rules.
_LIMITS = dict({"step_range_factors": [1e-2, 10.0], "end_factor": 20.0, "wall_s": 300.0},
               **study_rules.rules().get("limits", {}))
POINT_TIMEOUT = float(_LIMITS["wall_s"])


def run_settings(step: float = fs.STEP, t_end: Optional[float] = None, t_max: float = fs.REST_T_MAX,
                 zero_first: bool = False, wall_s: float = POINT_TIMEOUT) -> dict[str, Any]:
    """The run settings of a sweep: communication step, fixed end (or None: the rest rule with
    `t_max`), zero first inputs, and the wall-time limit of one point [s]."""
    return {"step": float(step), "t_end": None if t_end is None else float(t_end), "t_max": float(t_max),
            "zero_first": bool(zero_first), WALL: float(wall_s)}


def check_settings(settings: dict[str, Any], fmus_dir: str) -> None:
    """Refuse, before any work, settings no point can finish with -- the Rust engine's own check
    (crates/vdcs-tools/src/study/run.rs check_settings), from the plant's modelDescription: the step
    within 1/100 to 10 times its stepSize, the end after the impact and by 20 times its stopTime;
    and a wall-time limit that is not a positive number of seconds."""
    from fmpy import read_model_description
    plant = os.path.join(fmus_dir, fs.PLANT_FMU)
    try:
        de = read_model_description(plant, validate=False).defaultExperiment
    except Exception as e:  # missing, not a zip, no description: one line, not a traceback
        raise ValueError("%s: not a readable FMU (%s: %s)" % (plant, type(e).__name__, e)) from None
    step0 = float(de.stepSize) if de is not None and de.stepSize else 1e-3
    stop0 = float(de.stopTime) if de is not None and de.stopTime else 3.5
    lo, hi = (step0 * f for f in _LIMITS["step_range_factors"])
    end_max = stop0 * _LIMITS["end_factor"]
    h = settings["step"]
    if not (math.isfinite(h) and lo <= h <= hi):
        raise ValueError("--step %r: the communication step must be within %r ... %r s (1/100 to 10 times "
                         "the plant's step size)" % (h, lo, hi))
    t, name = ((settings["t_end"], "--t-end") if settings["t_end"] is not None
               else (settings["t_max"], "--t-max"))
    if not (math.isfinite(t) and fs.T_IMPACT + h < t <= end_max):
        raise ValueError("%s %r: the run must end after the impact at %r s and by %r s"
                         % (name, t, fs.T_IMPACT, end_max))
    w = settings.get(WALL, POINT_TIMEOUT)
    if not (math.isfinite(w) and w > 0):
        raise ValueError("--point-timeout %r: a wall-time limit > 0 s" % w)


# ---- from a point to the FMU parameters ----
def _role(family: str, role: str) -> list[tuple[str, str]]:
    """The members of a family's role as (component, variable), from the study's rules."""
    out = []
    for member in study_rules.families()[family]["roles"].get(role, []):
        fmu, _, var = member.partition(".")
        out.append((COMPONENTS[fmu], var))
    return out


def _rail_scale(study: Any, s: float) -> dict[str, float]:
    """`rail_scale`: the family's `scaled` members (the rail stiffnesses) times their start values."""
    if not s > 0.0:
        raise ValueError("rail_scale must be > 0, not %r" % s)
    out = {}
    for comp, var in _role(RAIL_SCALE, "scaled"):
        v = study.units[comp].vars.get(var)
        if v is not None:
            out[comp + "." + var] = float(v.start) * s
    if not out:
        raise ValueError("rail_scale: the FMUs have none of the rail stiffnesses the study's rules name")
    return out


def _under_pitch_target(study: Any, deg: float) -> dict[str, float]:
    """`under_pitch_target_deg`: `target` = -deg (radians), `zeroed` = 0 where the FMU has them, and
    `floor` lowered to the target when the target is below it."""
    target = -math.radians(deg)
    (tcomp, tvar), = _role(UNDER_PITCH_TARGET, "target")
    out = {tcomp + "." + tvar: target}
    for comp, var in _role(UNDER_PITCH_TARGET, "zeroed"):
        if var in study.units[comp].vars:
            out[comp + "." + var] = 0.0
    for comp, var in _role(UNDER_PITCH_TARGET, "floor"):
        if target < float(study.units[comp].vars[var].start):
            out[comp + "." + var] = target
    return out


def overrides(study: Any, point: Point) -> list[tuple[str, float]]:
    """The point's FMU parameters as [(component.variable, value)]; raises ValueError for a name
    that is no parameter of our FMUs (checked against their modelDescription)."""
    out = {}
    if RAIL_SCALE in point:
        out.update(_rail_scale(study, float(point[RAIL_SCALE])))
    if UNDER_PITCH_TARGET in point:
        out.update(_under_pitch_target(study, float(point[UNDER_PITCH_TARGET])))
    for name, value in point.items():
        if name in (SCENARIO, CASE, SPEED) or name in CONVENIENCE:
            continue
        comp, _, var = name.partition(".")
        if comp not in COMPONENTS or not var:
            raise ValueError("%r: not scenario, case, speed_kmh, %s or Component.variable (Component: "
                             "CrashPlant, AbsController, ActiveSuspension)" % (name, ", ".join(CONVENIENCE)))
        comp = COMPONENTS[comp]
        v = study.units[comp].vars.get(var)
        if v is None or v.causality != "parameter":
            raise ValueError("%r: %s has no parameter %r" % (name, comp, var))
        if (comp, var) in RESERVED:
            raise ValueError("%r is set by the study for every run (scenario, case, speed_kmh choose it)" % name)
        x = float(value)
        if not math.isfinite(x):
            raise ValueError("%s=%r: not a finite number" % (name, value))
        out[comp + "." + var] = x
    return sorted(out.items())


class Described:
    """Our three FMUs' modelDescriptions, read without unpacking the FMUs: all that checking
    points and mapping them onto parameters needs (`units[component].vars`, as fmpy_master's).
    fmpy reads FMI 2.0 (ScalarVariable) and FMI 3.0 (Float64, Int32, Boolean ...) descriptions
    into the same variables: name, causality, start; the FMI 3.0 FMUs' are the FMI 2.0 ones'."""

    class _Unit:
        def __init__(self, path: str) -> None:
            from fmpy import read_model_description
            try:
                md = read_model_description(path, validate=False)
            except Exception as e:  # missing, not a zip, no description: one line, not a traceback
                raise ValueError("%s: not a readable FMU (%s: %s)" % (path, type(e).__name__, e)) from None
            self.vars = {v.name: v for v in md.modelVariables}

    def __init__(self, fmus_dir: str) -> None:
        self.units = {fs.PLANT: self._Unit(os.path.join(fmus_dir, fs.PLANT_FMU)),
                      fs.ABS: self._Unit(os.path.join(fmus_dir, fs.ABS_FMU)),
                      fs.SUSPENSION: self._Unit(os.path.join(fmus_dir, fs.SUSPENSION_FMU))}

    def close(self) -> None:
        pass


def check_point(study: Any, point: Point) -> None:
    if point[SCENARIO] not in fs.SCENARIOS:
        raise ValueError("scenario %r: one of %s" % (point[SCENARIO], ", ".join(fs.SCENARIOS)))
    if point[CASE] not in fs.CASES:
        raise ValueError("case %r: one of %s" % (point[CASE], ", ".join(fs.CASES)))
    if not point[SPEED] > 0.0:
        raise ValueError("speed_kmh must be > 0, not %r" % point[SPEED])
    overrides(study, point)




# Parameters that act only once the car touches the barrier, as "component.variable": the model
# declares them (`after_contact` of `study --describe-json`; src/spec.rs `Acts`, checked by
# tests/after_contact.rs). Points that differ only in these share the initial-speed solve (its
# pre-impact runs never reach the barrier). Every crash run checks the impact speed and time
# (fmpy_master.run, the engine's check_impact), so a wrong sharing could not pass unnoticed.
AFTER_CONTACT = frozenset(COMPONENTS[f] + "." + v for f, _, v in
                          (n.partition(".") for n in study_rules.after_contact()))


def solve_key(point: Point, params: list[tuple[str, float]], settings: dict[str, Any]) -> str:
    """What the initial-speed solve of a point depends on."""
    shared = [(n, v) for n, v in params if n not in AFTER_CONTACT]
    return json.dumps([point[SCENARIO], point[CASE], point[SPEED], shared, settings["step"],
                       settings["zero_first"]])


