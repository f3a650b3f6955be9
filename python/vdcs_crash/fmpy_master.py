"""The study's coupled runs from Python, with fmpy's FMU2Slave (or FMU3Slave).

For users who work in Python: runs any scenario, VDCS case and impact speed
of the study (README) with the packed FMUs in fmus/ (FMI 2.0) or fmus/fmi3/
(FMI 3.0, `--fmi 3`, as the study's own `--fmi 3`), and prints the same
maxima as the study's own master (crates/vdcs-tools/src/study, `cargo run --bin study`). It
repeats that master's algorithm step for step -- the same components,
connections (equal names, or a mapping file), parameters, initial-speed
solver, Jacobi coupling at the same communication points t = k*h, and the
same rest rule -- so the two agree to rounding (tests/python checks 1e-9).

    vdcs-fmpy-study --scenario full --case abs --speed 70
    vdcs-fmpy-study --scenario offset --case under_pitch --speed 55 --json out.json
    vdcs-fmpy-study --case abs --speed 40 --controller-fmu my.fmu --mapping my.map
    vdcs-fmpy-study --fmi 3 --case abs --speed 70

Names of the FMU variables and the study's constants: read from the Rust study
(`study --describe-json`, vdcs_crash.rules), never restated here.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import sys
from typing import Any, Callable, Optional, Protocol

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from . import locate
from .rules import rules

# Every name and constant of the study comes from the Rust study itself
# (`study --describe-json`, crates/vdcs-tools/src/study/describe.rs; vdcs_crash.rules).
_R = rules()

# ---- the interface as the study sees it (crates/vdcs-tools/src/study/signals.rs) ----
PLANT, ABS, SUSPENSION = (_R["components"][k] for k in ("plant", "abs", "suspension"))
PLANT_FMU, ABS_FMU, SUSPENSION_FMU = (_R["fmus"][k] for k in ("plant", "abs", "suspension"))
P_SCENARIO, P_V0, P_D0 = (_R["parameters"][k] for k in ("scenario", "v0", "d0"))
AS_MODE, AS_IMPACT_SPEED = _R["parameters"]["suspension_mode"], _R["parameters"]["suspension_impact_speed"]
SPEED, DISTANCE, CONTACT = (_R["signals"][k] for k in ("speed", "distance", "contact"))
PITCH_RATE, YAW_RATE, DECEL_G = (_R["signals"][k] for k in ("pitch_rate", "yaw_rate", "decel_g"))
IMPACT_TIME, IMPACT_SPEED = _R["signals"]["impact_time"], _R["signals"]["impact_speed"]
MAXIMA = list(_R["maxima"])
DEG = _R["deg"]

SCENARIOS = {s["name"]: s["plant_code"] for s in _R["scenarios"]}
YAW_REPORTED = {s["name"]: s["yaw_reported"] for s in _R["scenarios"]}  # else the yaw maxima are 0
CASES = {c["name"]: (c["uses_abs"], c["suspension_mode"]) for c in _R["cases"]}  # (uses ABS, mode or None)
STUDY_COLUMNS = list(_R["metric_columns"])

# ---- the study's constants (crates/vdcs-tools/src/study/run.rs, solve.rs) ----
STEP = _R["step"]
T_IMPACT = _R["impact"]["t_impact"]
SPEED_TOLERANCE = _R["impact"]["speed_tolerance"]
SPEED_REQUIRED = _R["impact"]["speed_required"]
SPEED_USABLE = _R["impact"]["speed_usable"]  # kept, and reported, when nothing closer exists
CONTACT_TIME_TOLERANCE = _R["impact"]["contact_time_tolerance"]
CONTACT_ITERATIONS = _R["impact"]["contact_iterations"]
FAR_AWAY = _R["impact"]["far_away"]
IMPACT_TIME_CHECK = _R["impact"]["impact_time_check"]
MAX_EVALUATIONS = _R["solver"]["max_evaluations"]
BRACKET_COLLAPSED = _R["solver"]["bracket_collapsed"]
SCAN_STEP = _R["solver"]["scan_step"]
SCAN_POINTS = _R["solver"]["scan_points"]
SLOPE_LOW, SLOPE_HIGH = _R["solver"]["slope_range"]
REST_RATE_LIMIT = _R["rest"]["rate_limit"]
REST_DECEL_LIMIT = _R["rest"]["decel_limit"]
REST_HOLD = _R["rest"]["hold"]
REST_T_MAX = _R["rest"]["t_max"]


def steps_to(t: float, h: float) -> int:
    """Number of steps to t; Rust's f64::round (half away from zero) for t >= 0."""
    return int(math.floor(t / h + 0.5))


# Unpack folders are named after the process (vdcs_fmpy_<pid>_...): a process killed before it
# could remove its own leaves them to the next one (remove_stale_unpacked).
UNPACK_PREFIX = "vdcs_fmpy_"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_stale_unpacked() -> None:
    """Remove the unpack folders of processes that no longer run (ours only: by their prefix)."""
    import tempfile
    base = tempfile.gettempdir()
    for name in os.listdir(base):
        if not name.startswith(UNPACK_PREFIX):
            continue
        pid = name[len(UNPACK_PREFIX):].split("_", 1)[0]
        if pid.isdigit() and not _alive(int(pid)):
            shutil.rmtree(os.path.join(base, name), ignore_errors=True)


# The FMI versions of our FMUs: `package` writes the FMI 2.0 ones into fmus/, the FMI 3.0 ones
# (the same models) into fmus/fmi3/ -- as the study's `--fmi 2|3` (crates/vdcs-tools/src/study/run.rs
# FmiVersion).
FMI_VERSIONS = (2, 3)


def fmi_version(value: Any) -> int:
    """An `--fmi` value (2, 3, "2", "3.0", ...) as 2 or 3; ValueError with one line otherwise."""
    text = str(value).strip()
    for v in FMI_VERSIONS:
        if text in (str(v), "%d.0" % v):
            return v
    raise ValueError("--fmi %r: 2 or 3 (the FMI version of our FMUs: FMI 2.0 in fmus/, FMI 3.0 in fmus/fmi3/)"
                     % value)


def fmi_of(description_version: str) -> int:
    """The major FMI version of a modelDescription's fmiVersion ("2.0" -> 2, "3.0" -> 3)."""
    major = description_version.split(".", 1)[0]
    return int(major) if major.isdigit() else 0


def check_fmi(paths: list[str], fmi: int) -> None:
    """Refuse, before any work, FMUs that are not of FMI version `fmi`: a run asked for through
    FMI 3.0 must not silently run 2.0 (the study binary's own check, FmuSet::load_version)."""
    for path in paths:
        try:
            version = read_model_description(path, validate=False).fmiVersion
        except Exception as e:  # missing, not a zip, no description: one line, not a traceback
            raise ValueError("%s: not a readable FMU (%s: %s)" % (path, type(e).__name__, e)) from None
        if fmi_of(version) != fmi:
            raise ValueError("%s is an FMI %s FMU, not FMI %d.0 (FMI 2.0 FMUs are in fmus/, FMI 3.0 ones in "
                             "fmus/fmi3/; --fmi says which)" % (path, version, fmi))


def study_fmus(fmus_dir: str) -> list[str]:
    """The paths of our three FMUs in a folder."""
    return [os.path.join(fmus_dir, f) for f in (PLANT_FMU, ABS_FMU, SUSPENSION_FMU)]


class Unit:
    """One FMU: unpacked once (into a folder named after this process), its variables by name."""

    def __init__(self, path: str) -> None:
        import tempfile
        self.path = path
        if not os.path.isfile(path):  # one line naming what to give, not fmpy's traceback
            raise locate.NotFound("%s: no such FMU (give --fmus DIR or set %s=DIR)" % (path, locate.FMUS_ENV))
        self.md = read_model_description(path, validate=False)
        # FMI 3.0 has other calls (no setupExperiment, typed getters); the models are the same.
        self.fmi3 = fmi_of(self.md.fmiVersion) == 3
        self.unzipdir = extract(path, unzipdir=tempfile.mkdtemp(prefix="%s%d_" % (UNPACK_PREFIX, os.getpid())))
        self.vars: dict[str, Any] = {v.name: v for v in self.md.modelVariables}

    def slave(self, instance: str) -> Any:
        """A new fmpy slave of this FMU (FMU2Slave or FMU3Slave by its version), instantiated."""
        kind = FMU3Slave if self.fmi3 else FMU2Slave
        s = kind(guid=self.md.guid, unzipDirectory=self.unzipdir,
                 modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance)
        s.instantiate()
        return s

    def close(self) -> None:
        shutil.rmtree(self.unzipdir, ignore_errors=True)


# A connection of a mapping file: (component, variable) -> (component, variable).
Connection = tuple[tuple[str, ...], tuple[str, ...]]
# A user's controller in place of one of ours: (which it replaces, its FMU, its connections, its parameters).
Replacement = tuple[str, Unit, list[Connection], list[tuple[str, float]]]


def read_mapping(path: str) -> tuple[list[Connection], list[tuple[str, float]]]:
    """Lines `from.var -> to.var` and `set comp.var = value`; # comments."""
    conns: list[Connection] = []
    params: list[tuple[str, float]] = []
    with open(path) as f:
        for n, raw in enumerate(f, 1):
            line = raw.split("#")[0].strip()
            if not line:
                continue
            if line.startswith("set "):
                lhs, rhs = line[4:].split("=", 1)
                rhs = rhs.strip()
                value = 1.0 if rhs == "true" else 0.0 if rhs == "false" else float(rhs)
                params.append((lhs.strip(), value))
            elif "->" in line:
                a, b = line.split("->", 1)
                conns.append((tuple(a.strip().split(".", 1)), tuple(b.strip().split(".", 1))))
            else:
                raise ValueError("mapping line %d: %r" % (n, line))
    return conns, params


class StudyLike(Protocol):
    """What the runs below need of a study: a Study, or the sweep's Variant of one."""

    units: dict[str, Unit]
    replacement: Optional[Replacement]

    def components(self, case: str) -> list[tuple[str, Unit]]: ...

    def parameters(self, scenario: str, case: str, speed_kmh: float, v0: float,
                   d0: float) -> list[tuple[str, float]]: ...

    def build(self, scenario: str, case: str, speed_kmh: float, v0: float, d0: float) -> System: ...


class Study:
    """Our three FMUs of `fmus_dir` (each checked to be of FMI version `fmi` when given), and a
    user's controller FMU (of either version) in place of one of our controllers."""

    def __init__(self, fmus_dir: str, controller_fmu: Optional[str] = None, replaces: str = "abs",
                 mapping: Optional[str] = None, fmi: Optional[int] = None) -> None:
        remove_stale_unpacked()
        if fmi is not None:
            check_fmi(study_fmus(fmus_dir), fmi)
        self.units = {
            PLANT: Unit(os.path.join(fmus_dir, PLANT_FMU)),
            ABS: Unit(os.path.join(fmus_dir, ABS_FMU)),
            SUSPENSION: Unit(os.path.join(fmus_dir, SUSPENSION_FMU)),
        }
        self.replacement: Optional[Replacement] = None
        if controller_fmu is not None:
            conns, params = read_mapping(mapping) if mapping else ([], [])
            self.replacement = (replaces, Unit(controller_fmu), conns, params)

    def close(self) -> None:
        for u in self.units.values():
            u.close()
        if self.replacement:
            self.replacement[1].close()

    def components(self, case: str) -> list[tuple[str, Unit]]:
        uses_abs, mode = CASES[case]
        names = [PLANT] + ([ABS] if uses_abs else []) + ([SUSPENSION] if mode is not None else [])
        out: list[tuple[str, Unit]] = []
        for n in names:
            if self.replacement and self.replacement[0] == n:
                out.append((n, self.replacement[1]))
            else:
                out.append((n, self.units[n]))
        return out

    def parameters(self, scenario: str, case: str, speed_kmh: float, v0: float,
                   d0: float) -> list[tuple[str, float]]:
        p: list[tuple[str, float]] = [(PLANT + "." + P_SCENARIO, float(SCENARIOS[scenario])), (PLANT + "." + P_V0, v0),
                                      (PLANT + "." + P_D0, d0)]
        _, mode = CASES[case]
        replaced = self.replacement[0] if self.replacement else None
        if mode is not None and replaced != SUSPENSION:
            p.append((SUSPENSION + "." + AS_MODE, float(mode)))
            if AS_IMPACT_SPEED in self.units[SUSPENSION].vars:
                p.append((SUSPENSION + "." + AS_IMPACT_SPEED, speed_kmh / 3.6))
        if self.replacement:
            present = any(n == self.replacement[0] for n, _ in self.components(case))
            for name, value in self.replacement[3]:
                if present or name.split(".", 1)[0] == PLANT:
                    p.append((name, value))
        return p

    def build(self, scenario: str, case: str, speed_kmh: float, v0: float, d0: float) -> System:
        return System(self, scenario, case, speed_kmh, v0, d0)


# fmpy's get<Call>/set<Call> of each variable type, by FMI version; FMI 3.0 enumerations are Int64.
_CALLS_FMI2 = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean"}
_CALLS_FMI3 = dict({t: t for t in ("Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32",
                                   "Int64", "UInt64", "Boolean")}, Enumeration="Int64")
_FLOAT_CALLS = ("Real", "Float32", "Float64")


def _call(slave: Any, var: Any) -> str:
    """The fmpy call suffix that gets or sets `var` on `slave` (FMU2Slave or FMU3Slave)."""
    calls = _CALLS_FMI3 if isinstance(slave, FMU3Slave) else _CALLS_FMI2
    try:
        return calls[var.type]
    except KeyError:
        raise TypeError("%s: a %s variable cannot be coupled or set from a number" % (var.name, var.type)) from None


def reader(slave: Any, var: Any) -> Callable[[], float]:
    """A function reading `var` (an fmpy model variable) from `slave` as a float, whatever its
    type: the type's call chosen once, not at every read of the coupling's loop."""
    call = _call(slave, var)
    f, vr = getattr(slave, "get" + call), [var.valueReference]
    if call == "Boolean":
        return lambda: 1.0 if f(vr)[0] else 0.0
    return lambda: float(f(vr)[0])


def writer(slave: Any, var: Any) -> Callable[[float], None]:
    """A function setting `var` on `slave` from a float, converted to its type."""
    call = _call(slave, var)
    f, vr = getattr(slave, "set" + call), [var.valueReference]
    if call in _FLOAT_CALLS:
        return lambda x: f(vr, [x])
    if call == "Boolean":
        return lambda x: f(vr, [x != 0.0])
    return lambda x: f(vr, [int(x)])


def get(slave: Any, var: Any) -> float:
    """The value of `var` (an fmpy model variable) as a float, whatever its type."""
    return reader(slave, var)()


def put(slave: Any, var: Any, x: float) -> None:
    """Set `var` (an fmpy model variable) from a float, converted to its type."""
    writer(slave, var)(x)


class System:
    """The case's coupled FMUs; Jacobi steps like crates/fmi2-master/src/coupling.rs."""

    def __init__(self, study: StudyLike, scenario: str, case: str, speed_kmh: float, v0: float,
                 d0: float) -> None:
        self.comps: list[tuple[str, Unit, Any]] = []
        for name, unit in study.components(case):
            self.comps.append((name, unit, unit.slave(name)))
        self.by_name = {n: (u, s) for n, u, s in self.comps}
        # (read the output, set the input) of every connection
        self.conns: list[tuple[Callable[[], float], Callable[[float], None]]] = []
        fed: set[tuple[str, str]] = set()

        def connect(a: tuple[str, ...], b: tuple[str, ...]) -> None:
            (ac, av), (bc, bv) = a, b
            fu, tu = self.by_name[ac][0], self.by_name[bc][0]
            f, t = fu.vars[av], tu.vars[bv]
            if f.causality != "output" or t.causality != "input" or (bc, bv) in fed:
                raise ValueError("bad connection %s.%s -> %s.%s" % (ac, av, bc, bv))
            fed.add((bc, bv))
            self.conns.append((reader(self.by_name[ac][1], f), writer(self.by_name[bc][1], t)))

        if study.replacement:
            for a, b in study.replacement[2]:
                if a[0] in self.by_name and b[0] in self.by_name:
                    connect(a, b)
        for tn, tu, _ in self.comps:
            for v in tu.md.modelVariables:
                if v.causality != "input" or (tn, v.name) in fed:
                    continue
                src = [fn for fn, fu, _ in self.comps if fn != tn and v.name in fu.vars
                       and fu.vars[v.name].causality == "output"]
                if len(src) > 1:
                    raise ValueError("%s.%s: output of several components %s" % (tn, v.name, src))
                if src:
                    connect((src[0], v.name), (tn, v.name))
        for name, value in study.parameters(scenario, case, speed_kmh, v0, d0):
            c, v = name.split(".", 1)
            unit, slave = self.by_name[c]
            put(slave, unit.vars[v], value)
        self.steps_done = 0
        self.zero_first = False
        self.plant_readers: dict[str, Callable[[], float]] = {}

    def initialize(self) -> None:
        """Start at t = 0 without a stop time (FMI 3.0 has no setupExperiment: its
        enterInitializationMode takes the start time)."""
        for _, u, s in self.comps:
            if not u.fmi3:
                s.setupExperiment(startTime=0.0)
        for _, u, s in self.comps:
            if u.fmi3:
                s.enterInitializationMode(startTime=0.0)
            else:
                s.enterInitializationMode()
        for _, _, s in self.comps:
            s.exitInitializationMode()

    def step(self, t: float, h: float) -> None:
        zero = self.steps_done == 0 and self.zero_first
        values = [0.0 if zero else read() for read, _ in self.conns]
        for (_, write), x in zip(self.conns, values):
            write(x)
        for name, u, s in self.comps:
            done = s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            if u.fmi3 and any(done[:3]):  # as the Rust master: a fixed-step master has no events
                raise RuntimeError("%s: fmi3DoStep at t = %r s asked for an event, the end of the simulation or "
                                   "returned early (eventEncountered, terminateSimulation, earlyReturn = %s)"
                                   % (name, t, list(done[:3])))
        self.steps_done += 1

    def plant(self, name: str) -> float:
        """An output of the plant now (its reader made at the first call: the rest rule reads
        five at every step)."""
        read = self.plant_readers.get(name)
        if read is None:
            unit, slave = self.by_name[PLANT]
            read = self.plant_readers[name] = reader(slave, unit.vars[name])
        return read()

    def free(self) -> None:
        for _, _, s in self.comps:
            s.terminate()
            s.freeInstance()


def pre_impact(study: StudyLike, scenario: str, case: str, speed_kmh: float, v0: float, h: float,
               zero_first: bool) -> tuple[float, float]:
    sys_ = study.build(scenario, case, speed_kmh, v0, FAR_AWAY)
    sys_.zero_first = zero_first
    sys_.initialize()
    for k in range(steps_to(T_IMPACT, h)):
        sys_.step(k * h, h)
    speed, travelled = sys_.plant(SPEED), FAR_AWAY - sys_.plant(DISTANCE)
    sys_.free()
    return speed, travelled


def first_contact(study: StudyLike, scenario: str, case: str, speed_kmh: float, v0: float, d0: float, h: float,
                  zero_first: bool) -> float:
    """Time of first contact with the barrier at d0 (the plant's impact_time)."""
    sys_ = study.build(scenario, case, speed_kmh, v0, d0)
    sys_.zero_first = zero_first
    sys_.initialize()
    try:
        for k in range(steps_to(2.0 * T_IMPACT, h)):
            sys_.step(k * h, h)
            t = sys_.plant(IMPACT_TIME)
            if t >= 0.0:
                return t
    finally:
        sys_.free()
    raise RuntimeError("no contact within %r s with d0 = %r m" % (2.0 * T_IMPACT, d0))


def solve_case(study: StudyLike, scenario: str, case: str, speed_kmh: float, h: float,
               zero_first: bool) -> tuple[float, float, int]:
    """Initial speed, then the barrier placed for first contact at T_IMPACT (crates/vdcs-tools/src/study/run.rs)."""
    v0, d0, speed, evaluations = solve_initial_speed(
        speed_kmh / 3.6, SPEED_TOLERANCE, SPEED_USABLE,
        lambda x: pre_impact(study, scenario, case, speed_kmh, x, h, zero_first))
    for _ in range(CONTACT_ITERATIONS):
        t = first_contact(study, scenario, case, speed_kmh, v0, d0, h, zero_first)
        late = t - T_IMPACT
        if abs(late) < CONTACT_TIME_TOLERANCE:
            return v0, d0, evaluations
        d0 -= speed * late
        evaluations += 1
    raise RuntimeError("first contact not placed at %r s" % T_IMPACT)


# The pre-impact run of an initial speed: (speed at the impact time, distance travelled).
PreImpact = Callable[[float], tuple[float, float]]
# A solver's answer: (v0, d0, speed, evaluations).
Solution = tuple[float, float, float, int]


def solve_initial_speed(v_nominal: float, tolerance: float, acceptable: float, f: PreImpact) -> Solution:
    """The solver of crates/vdcs-tools/src/study/solve.rs, operation for operation."""
    x = v_nominal
    speed, travelled = f(x)
    r = speed - v_nominal
    evaluations = 1
    lo: Optional[tuple[float, float]] = None
    hi: Optional[tuple[float, float]] = None
    prev: Optional[tuple[float, float]] = None
    while True:
        if abs(r) < tolerance:
            return x, travelled, speed, evaluations
        if r < 0.0:
            lo = (x, r)
        else:
            hi = (x, r)
        collapsed = lo is not None and hi is not None and abs(hi[0] - lo[0]) < BRACKET_COLLAPSED
        if collapsed or evaluations >= MAX_EVALUATIONS:
            return scan(v_nominal, tolerance, acceptable, (x, travelled, speed, evaluations), f)
        slope = 1.0
        if prev is not None:
            xp, rp = prev
            try:
                s = (r - rp) / (x - xp)
            except ZeroDivisionError:
                s = math.nan
            if math.isfinite(s) and SLOPE_LOW <= s <= SLOPE_HIGH:
                slope = s
        nxt = x - r / slope
        if lo is not None and hi is not None:
            a, b = (lo[0], hi[0]) if lo[0] < hi[0] else (hi[0], lo[0])
            if not (a < nxt < b):
                nxt = 0.5 * (lo[0] + hi[0])
        prev = (x, r)
        x = nxt
        speed, travelled = f(x)
        r = speed - v_nominal
        evaluations += 1


def scan(v_nominal: float, tolerance: float, acceptable: float, centre: Solution, f: PreImpact) -> Solution:
    """The solver's last resort (crates/vdcs-tools/src/study/solve.rs): centre +- k * SCAN_STEP."""
    best = centre  # (v0, d0, speed, evaluations)
    evaluations = centre[3]
    for k in range(1, SCAN_POINTS + 1):
        for sign in (1.0, -1.0):
            x = centre[0] + sign * float(k) * SCAN_STEP
            speed, travelled = f(x)
            evaluations += 1
            r = speed - v_nominal
            if abs(r) < abs(best[2] - v_nominal):
                best = (x, travelled, speed, evaluations)
            if abs(r) < tolerance:
                return best
    best = (best[0], best[1], best[2], evaluations)
    if abs(best[2] - v_nominal) < acceptable:
        return best
    raise RuntimeError("initial speed not found (closest: v0 = %r, speed error %r)" % (best[0], best[2] - v_nominal))


def run(study: StudyLike, scenario: str, case: str, speed_kmh: float, h: float = STEP, t_end: Optional[float] = None,
        t_max: float = REST_T_MAX, zero_first: bool = False, v0: Optional[float] = None,
        d0: Optional[float] = None) -> dict[str, Any]:
    """Solve (unless v0 and d0 are given) and run one case; returns a dict."""
    evaluations = 0
    if v0 is None or d0 is None:
        v0, d0, evaluations = solve_case(study, scenario, case, speed_kmh, h, zero_first)
    sys_ = study.build(scenario, case, speed_kmh, v0, d0)
    sys_.zero_first = zero_first
    sys_.initialize()
    n_max = steps_to(t_end if t_end is not None else t_max, h)
    hold = steps_to(REST_HOLD, h)
    quiet, k, rest = 0, 0, False
    while k < n_max:
        sys_.step(k * h, h)
        k += 1
        if t_end is None:
            after = sys_.plant(IMPACT_TIME) >= 0.0 and sys_.plant(CONTACT) < 0.5
            still = (abs(sys_.plant(PITCH_RATE)) < REST_RATE_LIMIT and abs(sys_.plant(YAW_RATE)) < REST_RATE_LIMIT
                     and abs(sys_.plant(DECEL_G)) < REST_DECEL_LIMIT)
            quiet = quiet + 1 if (after and still) else 0
            if quiet >= hold:
                rest = True
                break
    m = [sys_.plant(n) for n in MAXIMA]
    yaw = YAW_REPORTED[scenario]
    values = [abs(m[0]), abs(m[1]), abs(m[2]) * DEG, abs(m[3]) * DEG] + \
             [abs(x) * DEG if yaw else 0.0 for x in m[4:]]
    out: dict[str, Any] = {
        "scenario": scenario, "case": case, "speed_kmh": speed_kmh, "v0": v0, "d0": d0,
        "solver_evaluations": evaluations, "impact_time": sys_.plant(IMPACT_TIME),
        "impact_speed": sys_.plant(IMPACT_SPEED), "end_time": k * h, "came_to_rest": rest,
    }
    out.update(dict(zip(STUDY_COLUMNS, values)))
    sys_.free()
    # As the master (crates/vdcs-tools/src/study/run.rs check_impact): the run must show the
    # impact the solve aimed at.
    dv = out["impact_speed"] - speed_kmh / 3.6
    if not abs(dv) < SPEED_USABLE:
        raise RuntimeError("impact speed %r m/s is %r m/s off the nominal" % (out["impact_speed"], dv))
    if not abs(out["impact_time"] - T_IMPACT) < IMPACT_TIME_CHECK:
        raise RuntimeError("first contact at %r s, not %r s" % (out["impact_time"], T_IMPACT))
    return out


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="vdcs-fmpy-study", description=(__doc__ or "").split("\n\n")[0])
    ap.add_argument("--fmus", help="folder of the three .fmu files (default $VDCS_FMUS, or the checkout's fmus/; "
                    "with --fmi 3 their fmi3/ subfolder)")
    ap.add_argument("--fmi", default="2", help="FMI version of our FMUs: 2 (default) or 3")
    ap.add_argument("--scenario", choices=list(SCENARIOS), default="full")
    ap.add_argument("--case", choices=list(CASES), default="abs")
    ap.add_argument("--speed", type=float, default=70.0, help="nominal impact speed [km/h]")
    ap.add_argument("--step", type=float, default=STEP, help="communication step [s]")
    ap.add_argument("--t-end", type=float, help="fixed end time instead of the rest rule")
    ap.add_argument("--t-max", type=float, default=REST_T_MAX)
    ap.add_argument("--zero-first-inputs", action="store_true")
    ap.add_argument("--v0", type=float, help="initial speed [m/s] (with --d0: skip the solve)")
    ap.add_argument("--d0", type=float, help="initial distance to the barrier [m]")
    ap.add_argument("--controller-fmu")
    ap.add_argument("--replaces", choices=[ABS, SUSPENSION], default=ABS)
    ap.add_argument("--mapping")
    ap.add_argument("--json", help="write the result here as JSON")
    a = ap.parse_args(argv)
    try:
        fmi = fmi_version(a.fmi)
        study = Study(locate.fmus_dir(a.fmus, fmi), a.controller_fmu, a.replaces, a.mapping, fmi)
    except ValueError as e:  # a bad --fmi, FMUs of the other version: one line, before any run
        raise SystemExit("vdcs-fmpy-study: %s" % e) from None
    try:
        r = run(study, a.scenario, a.case, a.speed, a.step, a.t_end, a.t_max, a.zero_first_inputs, a.v0, a.d0)
    finally:
        study.close()
    for key, value in r.items():
        print("%-22s %r" % (key, value))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(r, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
