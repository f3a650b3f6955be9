#!/usr/bin/env python3
"""Parameter sweeps of the coupled crash co-simulation, on all local cores or a Dask cluster.

Every point of a sweep is one full run of the study (the case's FMUs in a
Jacobi loop, the initial speed solved for the nominal impact speed at
t = 1.5 s, run until the car is at rest) with some FMU parameters changed,
by one of two engines with the same metrics: `rust` (default), the
project's master in the study binary's batch mode (`study --batch`,
crates/vdcs-tools/src/study/batch.rs), one process kept per worker; or `fmpy`, fmpy's
FMU2Slave in Python (scripts/fmpy_study.py). Points come from a grid, a Latin hypercube
sample, or any list of dicts:

    {"scenario": "offset", "case": "under_pitch", "speed_kmh": 70.0,
     "CrashPlant.mu_o": 0.8, "ActiveSuspension.force_max": 6000.0,
     "rail_scale": 1.2, "under_pitch_target_deg": 3.0}

Keys: `scenario`, `case`, `speed_kmh`; `Component.variable` for any
parameter of an FMU (Component = CrashPlant, AbsController or
ActiveSuspension, or the study's names plant, abs, suspension), except the
ones the study sets itself (scenario, v0, d0, mode, impact_speed); and two
conveniences that map onto real FMU parameters:

- `rail_scale`: multiplies the stiffness of every stage of the upper and
  lower rail curves (CrashPlant.rail_upper_k*, rail_lower_k*) -- the whole
  force-deformation curve scales by it, the stage breakpoints stay;
- `under_pitch_target_deg`: a fixed under-pitch target, degrees nose up:
  ActiveSuspension.target_pitch = -x deg, target_pitch_gain = 0,
  target_pitch_gain_high = 0 and approach_time_gain = 0 (no speed
  schedule, no knee, no approach phase) and target_pitch_min lowered to
  -x deg if x is beyond it.

An explicit `Component.variable` wins over a convenience key that sets the
same variable. Parameters of an FMU the case does not use are recorded but
have no effect (e.g. ActiveSuspension.* in the `abs` case).

Points that differ only in the rails' force-deformation curves (rail_scale, rail_upper_*,
rail_lower_*) share one initial-speed solve -- the rails act only after first contact -- and
the cluster or pool runs their crash runs once the solve is done; every crash run still checks
its impact speed and time as the study does.

Local runs use every core (a process pool, one engine per process); given a
Dask scheduler address the points run on that cluster's workers: this
module, fmpy_study.py, study_rules.py and the study's rules (study_rules.json)
are uploaded to them, the .fmu files and the Rust engine's binary are
scattered to them once as bytes (each worker process
writes them into its own temp dir, by digest, and starts its engine there).
Nothing relies on the repository being present on the workers, but they
need fmpy (and numpy) installed. `vdcs_sweep.py optimize` (vdcs_optimize.py)
tunes parameters with Optuna on the same engines and clusters.

The results file (CSV) gets one row per point as soon as it is done: the
point's key (hash of its parameters and the run settings), its parameters,
the study's metrics, the solved initial conditions, and an `error` column
(empty, or why the point failed -- the other points go on). Rerunning the
same command skips the keys already in the file, so an interrupted sweep
resumes where it stopped. At the end the file is rewritten in the points'
order (one row per point) and, when pyarrow is installed, also written as
Parquet beside it.

    python scripts/vdcs_sweep.py --out sweep.csv --scenarios full,offset --cases under_pitch \\
        --speeds 70 --grid under_pitch_target_deg=0,1,2,3,4 --grid rail_scale=0.8,1,1.25
    python scripts/vdcs_sweep.py --out lhs.csv --cases abs --lhs speed_kmh=25:85 \\
        --lhs CrashPlant.mu_o=0.5:1.0 --samples 40 --seed 1
    python scripts/vdcs_sweep.py ... --scheduler tcp://10.0.0.5:8786

Python:

    import vdcs_sweep as vs
    pts = vs.grid({"scenario": ["full"], "case": ["under_pitch"], "speed_kmh": [70],
                   "rail_scale": [0.8, 1.0, 1.25]})
    rows = vs.run_sweep(pts, "fmus", "sweep.csv")            # all local cores
    rows = vs.run_sweep(pts, "fmus", "sweep.csv", scheduler="tcp://host:8786")
"""

import argparse
import atexit
import csv
import hashlib
import io
import itertools
import json
import math
import os
import re
import shutil
import socket
import sys
import tempfile
import time
from typing import Optional

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)

import fmpy_study as fs  # noqa: E402
import study_rules  # noqa: E402

# ---- points ----
SCENARIO, CASE, SPEED = "scenario", "case", "speed_kmh"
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

# ---- the table ----
KEY, ERROR = "key", "error"
RESULT_COLUMNS = fs.STUDY_COLUMNS + ["v0", "d0", "solver_evaluations", "impact_time", "impact_speed",
                                     "end_time", "came_to_rest"]
INFO_COLUMNS = [ERROR, "seconds", "cpu_seconds", "solve_seconds", "worker", "fmus", "engine"]
# Columns a results file of an older version may lack: it resumes, without them.
LATER_COLUMNS = {"engine"}


def _normal(key, value):
    """Numbers as floats (70 and 70.0 are the same point), names as strings."""
    if key in (SCENARIO, CASE):
        return str(value)
    return float(value)


def normalise(point):
    """A point with the defaults filled in and its values in canonical types."""
    p = dict(DEFAULT_POINT)
    p.update(point)
    return {k: _normal(k, v) for k, v in p.items()}


def grid(axes, base=None):
    """Cartesian product of `axes` {name: [values]} (first axis slowest), on top of `base`."""
    names = list(axes)
    out = []
    for values in itertools.product(*(list(axes[n]) for n in names)):
        p = dict(base or {})
        p.update(zip(names, values))
        out.append(normalise(p))
    return out


def latin_hypercube(ranges, n, seed=0, base=None):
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


def point_key(point, settings):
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
# How much longer than the point's limit the sweep waits for the Rust engine's answer before it
# stops the engine (stuck inside one FMU step, where the engine cannot check its limit).
ENGINE_GRACE = 30.0


def run_settings(step: float = fs.STEP, t_end: Optional[float] = None, t_max: float = fs.REST_T_MAX,
                 zero_first: bool = False, wall_s: float = POINT_TIMEOUT) -> dict:
    """The run settings of a sweep: communication step, fixed end (or None: the rest rule with
    `t_max`), zero first inputs, and the wall-time limit of one point [s]."""
    return {"step": float(step), "t_end": None if t_end is None else float(t_end), "t_max": float(t_max),
            "zero_first": bool(zero_first), WALL: float(wall_s)}


def check_settings(settings: dict, fmus_dir: str) -> None:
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
def overrides(study, point):
    """The point's FMU parameters as [(component.variable, value)]; raises ValueError for a name
    that is no parameter of our FMUs (checked against their modelDescription)."""
    out = {}
    plant = study.units[fs.PLANT].vars
    susp = study.units[fs.SUSPENSION].vars
    if RAIL_SCALE in point:
        s = float(point[RAIL_SCALE])
        if not s > 0.0:
            raise ValueError("rail_scale must be > 0, not %r" % s)
        ks = [v for n, v in plant.items() if n.startswith(("rail_upper_k", "rail_lower_k"))]
        if not ks:
            raise ValueError("rail_scale: CrashPlant has no rail_upper_k*/rail_lower_k* parameters")
        for v in ks:
            out[fs.PLANT + "." + v.name] = float(v.start) * s
    if UNDER_PITCH_TARGET in point:
        target = -math.radians(float(point[UNDER_PITCH_TARGET]))
        out[fs.SUSPENSION + ".target_pitch"] = target
        out[fs.SUSPENSION + ".target_pitch_gain"] = 0.0
        if "target_pitch_gain_high" in susp:
            out[fs.SUSPENSION + ".target_pitch_gain_high"] = 0.0
        if "approach_time_gain" in susp:
            out[fs.SUSPENSION + ".approach_time_gain"] = 0.0
        floor = float(susp["target_pitch_min"].start)
        if target < floor:
            out[fs.SUSPENSION + ".target_pitch_min"] = target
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
    points and mapping them onto parameters needs (`units[component].vars`, as fmpy_study's)."""

    class _Unit:
        def __init__(self, path):
            from fmpy import read_model_description
            try:
                md = read_model_description(path, validate=False)
            except Exception as e:  # missing, not a zip, no description: one line, not a traceback
                raise ValueError("%s: not a readable FMU (%s: %s)" % (path, type(e).__name__, e)) from None
            self.vars = {v.name: v for v in md.modelVariables}

    def __init__(self, fmus_dir):
        self.units = {fs.PLANT: self._Unit(os.path.join(fmus_dir, fs.PLANT_FMU)),
                      fs.ABS: self._Unit(os.path.join(fmus_dir, fs.ABS_FMU)),
                      fs.SUSPENSION: self._Unit(os.path.join(fmus_dir, fs.SUSPENSION_FMU))}

    def close(self):
        pass


def check_point(study, point):
    if point[SCENARIO] not in fs.SCENARIOS:
        raise ValueError("scenario %r: one of %s" % (point[SCENARIO], ", ".join(fs.SCENARIOS)))
    if point[CASE] not in fs.CASES:
        raise ValueError("case %r: one of %s" % (point[CASE], ", ".join(fs.CASES)))
    if not point[SPEED] > 0.0:
        raise ValueError("speed_kmh must be > 0, not %r" % point[SPEED])
    overrides(study, point)


class Variant:
    """The study with a point's parameters added to every run it builds (the initial-speed
    solve's pre-impact runs too: friction or ABS changes move v0)."""

    def __init__(self, study, params, wall_s=None):
        self.study, self.params = study, params
        self.units, self.replacement = study.units, study.replacement
        self.built = []
        # the point's wall-time limit, checked at every communication point of its runs
        self.deadline = None if wall_s is None else (time.monotonic() + wall_s, wall_s)

    def components(self, case):
        return self.study.components(case)

    def parameters(self, scenario, case, speed_kmh, v0, d0):
        present = {n for n, _ in self.components(case)}
        extra = [(n, v) for n, v in self.params if n.split(".", 1)[0] in present]
        return self.study.parameters(scenario, case, speed_kmh, v0, d0) + extra

    def build(self, scenario, case, speed_kmh, v0, d0):
        sys_ = _System(self, scenario, case, speed_kmh, v0, d0)
        self.built.append(sys_)
        return sys_

    def cleanup(self):
        """Free the instances of runs that stopped on an error (fmpy_study frees only the runs
        that end normally): a worker that sees many failing points must not pile them up."""
        for sys_ in self.built:
            sys_.free()
        self.built = []


class _System(fs.System):
    def __init__(self, *args):
        self.comps, self.freed = [], False
        self.deadline = getattr(args[0], "deadline", None)
        try:
            super().__init__(*args)
        except Exception:
            self.free()
            raise

    def step(self, t, h):
        if self.deadline is not None and time.monotonic() >= self.deadline[0]:
            raise TimeoutError("wall-time limit of %r s reached (at t = %r s of a co-simulation); the point "
                               "was stopped" % (self.deadline[1], t))
        super().step(t, h)

    def free(self):
        if self.freed:
            return
        self.freed = True
        for _, _, s in self.comps:
            for call in (s.terminate, s.freeInstance):
                try:
                    call()
                except Exception:  # an instance in the error state refuses terminate; free it anyway
                    pass


# Parameters that act only once the car touches the barrier: the rails' force-deformation curves.
# Points that differ only in these share the initial-speed solve (its pre-impact runs never reach
# the barrier, and first contact is the bumper's, before any rail force). Every crash run checks
# the impact speed and time (fmpy_study.run, the engine's check_impact), so a wrong sharing could
# not pass unnoticed.
CRASH_ONLY = re.compile(r"^plant\.rail_(upper|lower)_(k\d+|d\d+|stages)$")


def solve_key(point, params, settings):
    """What the initial-speed solve of a point depends on."""
    shared = [(n, v) for n, v in params if not CRASH_ONLY.match(n)]
    return json.dumps([point[SCENARIO], point[CASE], point[SPEED], shared, settings["step"],
                       settings["zero_first"]])


# ---- engines: what runs a point ----
ENGINES = ("rust", "fmpy")
DEFAULT_ENGINE = "rust"
# The study binary of this repository; its `--batch` mode is the Rust engine (crates/vdcs-tools/src/study/batch.rs).
# A Dask scheduler in this process (a LocalCluster) reloads this module from its uploaded copy,
# elsewhere: a reload keeps the module's globals, so the first value (the repository's) stays.
DEFAULT_FMUS = globals().get("DEFAULT_FMUS") or os.path.normpath(os.path.join(HERE, "..", "fmus"))
ENGINE_BIN = globals().get("ENGINE_BIN") or os.path.normpath(os.path.join(HERE, "..", "target", "release",
                                                                          "study"))


class EngineError(RuntimeError):
    """A point the engine answered with an error, or an engine process that died."""


class Controller:
    """A user's controller FMU in place of one of ours (as the study's --controller-fmu,
    --replaces, --mapping)."""

    def __init__(self, fmu: str, replaces: str = "abs", mapping: Optional[str] = None) -> None:
        if replaces not in (fs.ABS, fs.SUSPENSION):
            raise ValueError("replaces %r: %s or %s" % (replaces, fs.ABS, fs.SUSPENSION))
        if not os.path.isfile(fmu):
            raise ValueError("controller FMU %s: no such file" % fmu)
        if mapping is not None and not os.path.isfile(mapping):
            raise ValueError("mapping %s: no such file" % mapping)
        self.fmu, self.replaces, self.mapping = os.path.abspath(fmu), replaces, mapping

    def is_pythonfmu(self) -> bool:
        """Whether the FMU was made with pythonfmu: its library expects the Python interpreter's
        symbols in the process that loads it (fmpy's has them, the Rust engine's has not)."""
        import zipfile
        try:
            with zipfile.ZipFile(self.fmu) as z:
                names = z.namelist()
                if "resources/slavemodule.txt" in names:
                    return True
                libs = [n for n in names if n.startswith("binaries/") and n.endswith(".so")]
                return any(b"PyGILState_Ensure" in z.read(n) for n in libs)
        except (OSError, zipfile.BadZipFile):
            return False

    def study_args(self) -> tuple:
        """fmpy_study.Study's arguments after the FMU folder."""
        return self.fmu, self.replaces, self.mapping


class FmpyEngine:
    """Points through fmpy's FMU2Slave in this Python process (scripts/fmpy_study.py)."""

    name = "fmpy"

    def __init__(self, fmus_dir: str, controller: Optional[Controller] = None) -> None:
        self.study = fs.Study(fmus_dir, *(controller.study_args() if controller else ()))
        self.label = "fmpy"

    def solve(self, point, params, settings):
        variant = Variant(self.study, params, settings.get(WALL))
        try:
            v0, d0, n = fs.solve_case(variant, point[SCENARIO], point[CASE], point[SPEED], settings["step"],
                                      settings["zero_first"])
        finally:
            variant.cleanup()
        return {"v0": v0, "d0": d0, "solver_evaluations": n}

    def run(self, point, params, settings, given):
        variant = Variant(self.study, params, settings.get(WALL))
        try:
            return fs.run(variant, point[SCENARIO], point[CASE], point[SPEED], h=settings["step"],
                          t_end=settings["t_end"], t_max=settings["t_max"], zero_first=settings["zero_first"],
                          **given)
        finally:
            variant.cleanup()

    def cpu_seconds(self):
        return 0.0  # the runs are this process's own CPU time

    def close(self):
        self.study.close()


def _proc_cpu(pid: int) -> float:
    """CPU seconds (user + system) of a child process so far, from /proc; 0 where there is none."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return 0.0


def _token(name, value):
    if re.search(r"[\s=]", name):
        raise ValueError("parameter name %r: no spaces or '=' in the Rust engine's requests" % name)
    return "%s=%r" % (name, float(value))


class RustEngine:
    """Points through the project's Rust master: one `study --batch` process, started once and
    fed one point per request line (crates/vdcs-tools/src/study/batch.rs); it loads (unpacks) the FMUs once.
    A process that dies (a crashing FMU) fails its point and is started again for the next."""

    name = "rust"

    def __init__(self, binary: str, fmus_dir: str, controller: Optional[Controller] = None) -> None:
        if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
            raise ValueError("Rust engine %s not found: build it with `cargo build --release` (or use "
                             "--engine fmpy)" % binary)
        self.cmd = [binary, "--batch", "--fmus", fmus_dir]
        if controller is not None:
            self.cmd += ["--controller-fmu", controller.fmu, "--replaces", controller.replaces]
            if controller.mapping:
                self.cmd += ["--mapping", controller.mapping]
        self.proc = None
        self.pid = None
        self._start()

    @property
    def label(self):
        return "rust:%d" % self.pid

    def _start(self):
        import subprocess
        # stderr stays the worker's: the FMUs' log messages (why a value was refused) go there.
        self.proc = subprocess.Popen(self.cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                                     bufsize=1)
        ready = self._read()
        if not ready.get("ready"):
            raise EngineError("the Rust engine did not start: %s" % ready.get("error", ready))
        self.pid = ready["pid"]

    def _read(self, timeout=None):
        if timeout is not None:
            import select
            ready, _, _ = select.select([self.proc.stdout], [], [], timeout)
            if not ready:  # the engine is stuck inside a step: stop it, the next point starts another
                self.proc.kill()
                self.proc.wait()
                self.proc = None
                raise EngineError("no answer within %r s (the point's wall-time limit and %r s): the "
                                  "engine was stopped" % (timeout, ENGINE_GRACE))
        line = self.proc.stdout.readline()
        if not line:
            status = self.proc.wait()
            self.proc = None
            raise EngineError("the Rust engine (%s) ended with status %s" % (" ".join(self.cmd), status))
        return json.loads(line)

    def request(self, line: str, timeout: Optional[float] = None) -> dict:
        if self.proc is None:
            self._start()
        try:
            self.proc.stdin.write(line + "\n")
            self.proc.stdin.flush()
        except OSError:
            pass  # it died; _read says how
        answer = self._read(timeout)
        if not answer.get("ok"):
            raise EngineError(answer.get("error", "no answer"))
        return answer

    @staticmethod
    def _head(op, point, params, settings):
        words = [op, "scenario=" + point[SCENARIO], "case=" + point[CASE], _token("speed_kmh", point[SPEED]),
                 _token("step", settings["step"]), "zero_first=%d" % bool(settings["zero_first"])]
        if settings.get(WALL) is not None:
            words.append(_token(WALL, settings[WALL]))
        return words + [_token(n, v) for n, v in params]

    @staticmethod
    def _timeout(settings):
        w = settings.get(WALL)
        return None if w is None else w + ENGINE_GRACE

    def solve(self, point, params, settings):
        a = self.request(" ".join(self._head("solve", point, params, settings)), self._timeout(settings))
        return {"v0": a["v0"], "d0": a["d0"], "solver_evaluations": a["solver_evaluations"]}

    def run(self, point, params, settings, given):
        words = self._head("run", point, params, settings)
        if settings["t_end"] is not None:
            words.append(_token("t_end", settings["t_end"]))
        else:
            words.append(_token("t_max", settings["t_max"]))
        if given:
            words += [_token("v0", given["v0"]), _token("d0", given["d0"])]
        a = self.request(" ".join(words), self._timeout(settings))
        return {c: a[c] for c in RESULT_COLUMNS}

    def cpu_seconds(self):
        return _proc_cpu(self.pid) if self.proc is not None else 0.0

    def close(self):
        if self.proc is not None:
            self.proc.stdin.close()
            self.proc.wait()
            self.proc.stdout.close()
            self.proc = None


def make_engine(engine: str, fmus_dir: str, controller: Optional[Controller] = None, binary: Optional[str] = None):
    if engine == "rust":
        return RustEngine(binary or ENGINE_BIN, fmus_dir, controller)
    if engine == "fmpy":
        return FmpyEngine(fmus_dir, controller)
    raise ValueError("engine %r: one of %s" % (engine, ", ".join(ENGINES)))


def _error(e):
    return "%s: %s" % (type(e).__name__, e)


def solve_point(engine, point: dict, params: list, settings: dict) -> dict:
    """The initial conditions of a point: {v0, d0, solver_evaluations, error, seconds}."""
    point = normalise(point)
    t0 = time.perf_counter()
    try:
        out = engine.solve(point, params, settings)
        out.update({ERROR: "", "seconds": time.perf_counter() - t0})
        return out
    except Exception as e:
        return {ERROR: _error(e)}


def evaluate(engine, point: dict, params: list, settings: dict, solution: Optional[dict] = None) -> dict:
    """One point: its row (parameters, metrics, error). Never raises for a failing run.
    `params`: overrides(point); `solution`: the point's initial conditions from solve_point
    (else solved here)."""
    point = normalise(point)
    row = dict(point)
    row[KEY] = point_key(point, settings)
    t0, c0, e0 = time.perf_counter(), time.process_time(), engine.cpu_seconds()
    try:
        if solution is not None and solution[ERROR]:
            raise RuntimeError("initial-speed solve: " + solution[ERROR])
        given = {} if solution is None else {"v0": solution["v0"], "d0": solution["d0"]}
        r = engine.run(point, params, settings, given)
        if solution is not None:
            r["solver_evaluations"] = solution["solver_evaluations"]
            row["solve_seconds"] = solution["seconds"]  # shared by the points of its group
        row.update({c: r[c] for c in RESULT_COLUMNS})
        row[ERROR] = ""
    except Exception as e:  # the point's failure goes into its row, the sweep goes on
        row[ERROR] = _error(e)
    # The crash run's wall and CPU time (the solve is timed apart: it may serve several points);
    # the CPU time includes the engine process's.
    row["seconds"] = time.perf_counter() - t0
    row["cpu_seconds"] = time.process_time() - c0 + engine.cpu_seconds() - e0
    row["worker"] = "%s:%d" % (socket.gethostname(), os.getpid())
    row["engine"] = engine.label
    return row


# ---- what a worker gets: the FMUs and the engine, as bytes named by their digest ----
FMU_NAMES = (fs.PLANT_FMU, fs.ABS_FMU, fs.SUSPENSION_FMU)
CONTROLLER_FMU, MAPPING_FILE = "controller.fmu", "controller.map"


def _read(path):
    with open(path, "rb") as f:
        return f.read()


def bundle(fmus_dir: str, controller: Optional[Controller] = None) -> dict:
    """The three .fmu files (and a user's controller FMU with its mapping) as bytes, with a
    digest naming them: what a remote worker gets, and what the table's `fmus` column says."""
    blobs = {name: _read(os.path.join(fmus_dir, name)) for name in FMU_NAMES}
    replaces = None
    if controller is not None:
        blobs[CONTROLLER_FMU] = _read(controller.fmu)
        if controller.mapping:
            blobs[MAPPING_FILE] = _read(controller.mapping)
        replaces = controller.replaces
    return {"digest": fmus_digest(blobs, replaces), "files": blobs, "replaces": replaces}


def fmus_digest(blobs, replaces=None):
    h = hashlib.sha256()
    for name in sorted(blobs):
        h.update(name.encode() + b"\0" + hashlib.sha256(blobs[name]).digest())
    if replaces:
        h.update(b"replaces\0" + replaces.encode())
    return h.hexdigest()[:16]


def engine_bundle(engine: str, binary: Optional[str] = None) -> Optional[dict]:
    """The Rust engine's binary as bytes with its digest (None for fmpy: the workers have it)."""
    if engine != "rust":
        return None
    path = binary or ENGINE_BIN
    if not os.path.isfile(path):
        raise ValueError("Rust engine %s not found: build it with `cargo build --release` (or use "
                         "--engine fmpy)" % path)
    data = _read(path)
    return {"digest": hashlib.sha256(data).hexdigest()[:16], "data": data}


class _Cache:
    """This process's engines by the digests of their FMUs and binary: the FMUs are unpacked,
    and an engine process started, once per worker process, not once per point. Lives in the
    worker process only (a task's state is its arguments)."""

    def __init__(self):
        self.engines = {}
        self.dirs = []
        atexit.register(self.close)

    def _folder(self, digest, files):
        d = tempfile.mkdtemp(prefix="vdcs_sweep_%s_" % digest)
        self.dirs.append(d)
        for name, data in files.items():
            with open(os.path.join(d, name), "wb") as f:
                f.write(data)
        return d

    def get(self, engine, fmus, binary=None):
        key = (engine, fmus["digest"], binary["digest"] if binary else None)
        e = self.engines.get(key)
        if e is None:
            d = self._folder(fmus["digest"], fmus["files"])
            controller = None
            if fmus.get("replaces"):
                m = os.path.join(d, MAPPING_FILE)
                controller = Controller(os.path.join(d, CONTROLLER_FMU), fmus["replaces"],
                                        m if MAPPING_FILE in fmus["files"] else None)
            path = None
            if binary is not None:
                path = os.path.join(self._folder(binary["digest"], {"study": binary["data"]}), "study")
                os.chmod(path, 0o755)
            e = self.engines[key] = make_engine(engine, d, controller, path)
        return e

    def close(self):
        for e in self.engines.values():
            e.close()
        for d in self.dirs:
            shutil.rmtree(d, ignore_errors=True)
        self.engines, self.dirs = {}, []


_CACHE = globals().get("_CACHE") or _Cache()  # a reload by upload_file keeps the engines


def remote_solve(point, params, settings, engine, fmus, binary):
    """A Dask task: `fmus` and `binary` are the scattered bundles."""
    return solve_point(_CACHE.get(engine, fmus, binary), point, params, settings)


def remote_point(point, params, settings, engine, fmus, binary, solution=None):
    """A Dask task: `fmus`, `binary` the scattered bundles, `solution` the result of remote_solve."""
    row = evaluate(_CACHE.get(engine, fmus, binary), point, params, settings, solution)
    row["fmus"] = fmus["digest"]
    return row


_LOCAL = {}


def _local_init(engine, fmus_dir, controller, binary, digest):
    _LOCAL["engine"] = make_engine(engine, fmus_dir, controller, binary)
    _LOCAL["digest"] = digest
    atexit.register(_LOCAL["engine"].close)


def local_solve(point, params, settings):
    return solve_point(_LOCAL["engine"], point, params, settings)


def local_point(point, params, settings, solution=None):
    row = evaluate(_LOCAL["engine"], point, params, settings, solution)
    row["fmus"] = _LOCAL["digest"]
    return row


# ---- the results file ----
def columns(points):
    params = []
    for p in points:
        for k in p:
            if k not in params:
                params.append(k)
    return [KEY] + params + RESULT_COLUMNS + INFO_COLUMNS


def _cell(x):
    if x is None:
        return ""
    if isinstance(x, float):
        return repr(x)  # round-trips: the table holds every digit the run computed
    return str(x)


def _typed(col, text):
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


def read_table(path):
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

    def __init__(self, path, cols):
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
    def _open_locked(path):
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

    def append(self, row):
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

    def close(self):
        """Close the file and release the lock."""
        try:
            self.text.close()
        except ValueError:  # already closed
            pass

    def finish(self, keys):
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


def write_parquet(csv_path, rows, cols):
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


# ---- progress ----
class Progress:
    """Points done, points per second and the time left: tqdm's bar when it is installed, else a
    one-line counter. It counts rows as they come back, so it is the same on a cluster."""

    def __init__(self, total, enabled=True):
        self.total, self.n, self.failed, self.t0 = total, 0, 0, time.perf_counter()
        self.bar = None
        self.enabled = enabled
        if enabled:
            try:
                from tqdm import tqdm
                self.bar = tqdm(total=total, unit="pt", dynamic_ncols=True)
            except ImportError:
                pass

    def update(self, row):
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

    def close(self):
        if self.bar is not None:
            self.bar.close()


# ---- running ----
def default_workers():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


class Job:
    """How and where the points run: the engine, the FMUs (and a user's controller), the binary."""

    def __init__(self, fmus_dir: str, engine: str = DEFAULT_ENGINE, controller: Optional[Controller] = None,
                 binary: Optional[str] = None) -> None:
        if engine not in ENGINES:
            raise ValueError("engine %r: one of %s" % (engine, ", ".join(ENGINES)))
        self.fmus_dir, self.engine, self.controller = fmus_dir, engine, controller
        self.binary = binary or (ENGINE_BIN if engine == "rust" else None)
        self.fmus = bundle(fmus_dir, controller)
        self.digest = self.fmus["digest"]

    def make(self):
        return make_engine(self.engine, self.fmus_dir, self.controller, self.binary)

    def key(self):
        """What an engine kept from an earlier sweep must match to serve this one."""
        ctl = self.controller.study_args() if self.controller else None
        return (self.engine, os.path.abspath(self.fmus_dir), self.digest, ctl, self.binary)


# Engines and process pools of this process, kept from one sweep to the next (a series of sweeps,
# as optimize runs them, starts them once); closed at exit.
_KEPT = globals().get("_KEPT", {})  # (a reload by a Dask scheduler here keeps it, see ENGINE_BIN)


def _kept(key, make, close):
    if key not in _KEPT:
        _KEPT[key] = (make(), close)
    return _KEPT[key][0]


def _drop(key):
    if key in _KEPT:
        obj, close = _KEPT.pop(key)
        close(obj)


@atexit.register
def _close_kept():
    for key in list(_KEPT):
        _drop(key)


def _inline(groups, settings, job):
    key = ("inline",) + job.key()
    engine = _kept(key, job.make, lambda e: e.close())
    try:
        for (rep, rep_params), pts in groups:
            sol = solve_point(engine, rep, rep_params, settings)
            for p, params in pts:
                row = evaluate(engine, p, params, settings, sol)
                row["fmus"] = job.digest
                yield row
    except BaseException:  # an interrupted engine may be mid-answer: start afresh next time
        _drop(key)
        raise


def _processes(groups, settings, job, workers):
    import concurrent.futures as cf
    import multiprocessing as mp
    # spawn: no fork of a process that may hold threads (tqdm's monitor, a Dask client).
    key = ("pool", workers) + job.key()
    ex = _kept(key, lambda: cf.ProcessPoolExecutor(
        max_workers=workers, mp_context=mp.get_context("spawn"), initializer=_local_init,
        initargs=(job.engine, job.fmus_dir, job.controller, job.binary, job.digest)),
        lambda ex: ex.shutdown(wait=True, cancel_futures=True))
    ok = False
    pending = {ex.submit(local_solve, rep, rep_params, settings): (None, pts) for (rep, rep_params), pts in groups}
    try:
        while pending:
            done, _ = cf.wait(pending, return_when=cf.FIRST_COMPLETED)
            for fut in done:
                point, pts = pending.pop(fut)
                if point is None:  # a solve: its points can run now
                    try:
                        sol = fut.result()
                    except Exception as e:  # a worker process died
                        sol = {ERROR: _error(e)}
                    for p, params in pts:
                        pending[ex.submit(local_point, p, params, settings, sol)] = (p, None)
                else:
                    try:
                        yield fut.result()
                    except Exception as e:
                        yield _failed(point, settings, e)
        ok = True
    finally:
        if not ok:  # interrupted, or a worker process died (a broken pool): start afresh next time
            _drop(key)


def _dask(groups, settings, job, scheduler):
    from distributed import Client, as_completed
    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        fmus, binary = _send(client, job)
        futures, points = [], {}
        for (rep, rep_params), pts in groups:
            # The cluster's own dependency tracking: a point's run waits for its group's solve.
            sol = client.submit(remote_solve, rep, rep_params, settings, job.engine, fmus, binary, pure=False)
            for p, params in pts:
                f = client.submit(remote_point, p, params, settings, job.engine, fmus, binary, sol, pure=False)
                futures.append(f)
                points[f.key] = p
        try:
            for fut in as_completed(futures):
                try:
                    yield fut.result()
                except Exception as e:  # a lost worker, a task the cluster gave up on
                    yield _failed(points[fut.key], settings, e)
                fut.release()
        finally:
            client.cancel(futures)
    finally:
        if client is not scheduler:
            client.close()


# What this client already sent to a cluster: (client id, digests) -> the scattered futures.
# Kept alive here so that a series of sweeps on one client (optimize) sends them once.
_SENT = globals().get("_SENT", {})


def _send(client, job):
    """The workers import this code from the uploaded files, not from a repository; they get the
    FMUs and the engine's binary as scattered bytes (unpacked once per worker process, by digest)."""
    binary = engine_bundle(job.engine, job.binary)
    key = (client.id, job.digest, binary["digest"] if binary else None)
    if key not in _SENT:
        if not any(k[0] == client.id for k in _SENT):
            # The study's rules first: the workers have no study binary to ask.
            with tempfile.TemporaryDirectory() as folder:
                client.upload_file(study_rules.write(folder))
            client.upload_file(os.path.join(HERE, "study_rules.py"))
            client.upload_file(os.path.join(HERE, "fmpy_study.py"))
            client.upload_file(os.path.abspath(__file__))
        fmus = client.scatter(job.fmus, broadcast=True)
        _SENT[key] = (fmus, client.scatter(binary, broadcast=True) if binary is not None else None)
    return _SENT[key]


def _failed(point, settings, e):
    row = dict(normalise(point))
    row[KEY] = point_key(point, settings)
    row[ERROR] = _error(e)
    return row


def prepare(points: list, job: Job, settings: dict) -> tuple:
    """The points normalised, each with its FMU parameters (checked against the FMUs'
    modelDescription before anything runs), and their keys."""
    points = [normalise(p) for p in points]
    study = Described(job.fmus_dir)
    try:
        for p in points:
            check_point(study, p)
        params = [overrides(study, p) for p in points]
    finally:
        study.close()
    keys = [point_key(p, settings) for p in points]
    if len(set(keys)) != len(keys):
        raise ValueError("the sweep holds the same point twice")
    return points, params, keys


def _where(scheduler, workers):
    if scheduler is not None:
        return "Dask cluster %s" % getattr(getattr(scheduler, "scheduler", None), "address", scheduler)
    n = workers or default_workers()
    return "%d local process%s" % (n, "" if n == 1 else "es")


def _rows(groups, settings, job, workers, scheduler):
    if scheduler is not None:
        return _dask(groups, settings, job, scheduler)
    if (workers or default_workers()) == 1:
        return _inline(groups, settings, job)
    n = min(workers or default_workers(), sum(len(pts) for _, pts in groups))
    return _processes(groups, settings, job, n)


def run_sweep(points, fmus_dir, out, workers=None, scheduler=None, settings=None, retry_failed=False,
              progress=True, log=None, engine=DEFAULT_ENGINE, controller=None, binary=None):
    """Run every point not yet in `out` and return the table (one typed dict per point, in the
    points' order). workers: local processes (default: every core; 1 = in this process);
    scheduler: a Dask scheduler address or distributed.Client (then `workers` is ignored);
    engine: "rust" (the study binary's batch mode, `binary`, default target/release/study) or
    "fmpy"; controller: a Controller (a user's FMU in place of one of ours)."""
    log = log or (lambda s: print(s, file=sys.stderr))
    settings = settings or run_settings()
    check_table_path(out)  # before any work: not a file of the user's, not a device
    check_parquet_path(out)
    fs.remove_stale_unpacked()  # what killed sweeps left in the temp dir
    check_settings(settings, fmus_dir)
    job = Job(fmus_dir, engine, controller, binary)
    if (engine == "rust" and scheduler is None and controller is not None and controller.is_pythonfmu()
            and "libpython" not in os.environ.get("LD_PRELOAD", "")):
        raise ValueError("%s is a pythonfmu FMU: the Rust engine loads it only with the interpreter's "
                         "library preloaded, LD_PRELOAD=$(python3 -c 'import sysconfig, os; print(os.path.join("
                         "sysconfig.get_config_var(\"LIBDIR\"), sysconfig.get_config_var(\"INSTSONAME\")))') "
                         "(docs/sweeps.md), or use --engine fmpy" % controller.fmu)
    if engine == "rust" and not os.path.isfile(job.binary):  # an error before anything runs
        raise ValueError("Rust engine %s not found: build it with `cargo build --release` (or use "
                         "--engine fmpy)" % job.binary)
    points, params, keys = prepare(points, job, settings)
    table = Table(out, columns(points))
    # A row counts only if it was computed with these very FMU files: after a rebuild with other
    # physics the points run again (and their new rows replace the old ones).
    done = {r[KEY] for r in table.rows if r.get("fmus") == job.digest and (not retry_failed or not r.get(ERROR))}
    stale = len({r[KEY] for r in table.rows if r.get("fmus") != job.digest} & set(keys))
    if stale:
        log("sweep: %d rows of %s were computed with other FMUs; those points run again" % (stale, out))
    groups = {}
    for p, ps, k in zip(points, params, keys):
        if k not in done:
            groups.setdefault(solve_key(p, ps, settings), ((p, ps), []))[1].append((p, ps))
    groups = list(groups.values())
    todo = sum(len(pts) for _, pts in groups)
    log("sweep: %d points, %d already in %s, %d to run (%d initial-speed solves) on %s, %s engine"
        % (len(points), len(points) - todo, out, todo, len(groups), _where(scheduler, workers), engine))
    bar = Progress(todo, progress)
    t0 = time.perf_counter()
    try:
        for row in (_rows(groups, settings, job, workers, scheduler) if todo else ()):
            if not row.get("fmus"):  # a task the cluster lost: no worker said which FMUs it had
                row["fmus"] = job.digest
            table.append(row)
            bar.update(row)
    except KeyboardInterrupt:
        bar.close()
        table.close()
        log("interrupted after %d of %d points; run the same sweep again to resume" % (bar.n, todo))
        raise
    bar.close()
    wall = time.perf_counter() - t0
    try:
        final = table.finish(keys)  # under the lock: no other sweep appends meanwhile
    finally:
        table.close()
    pq = write_parquet(out, final, table.cols)
    failed = sum(1 for r in final if r.get(ERROR))
    if todo:
        log("ran %d points in %.1f s: %.3f points/s, %d failed" % (todo, wall, todo / wall, bar.failed))
    log("wrote %s%s (%d rows, %d with an error)" % (out, " and " + pq if pq else "", len(final), failed))
    want = set(keys)
    return [r for r in final if r[KEY] in want]


# ---- command line ----
def _values(text, flag="--speeds"):
    """The comma-separated values of an axis; refuses an empty list and a value given twice."""
    vals = [x.strip() for x in text.split(",") if x.strip()]
    if not vals:
        raise SystemExit("%s %r: no values (the sweep would have no points)" % (flag, text))
    seen = set()
    for v in vals:
        if v in seen:
            raise SystemExit("%s %s: %s given twice (the sweep would run the same point twice)"
                             % (flag, text, v))
        seen.add(v)
    return vals


def _numbers(vals, flag):
    """Floats of an axis's values, finite and each once; one clear line otherwise."""
    out = []
    for v in vals:
        try:
            x = float(v)
        except ValueError:
            raise SystemExit("%s: %r is not a number" % (flag, v)) from None
        if not math.isfinite(x):
            raise SystemExit("%s: %r is not a finite number" % (flag, v))
        if x in out:
            raise SystemExit("%s: %r given twice (the same point twice)" % (flag, v))
        out.append(x)
    return out


def _assignment(text, flag):
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise SystemExit("%s wants NAME=VALUES, not %r" % (flag, text))
    return name.strip(), value.strip()


def points_from_args(a):
    """The points of the command line: the grid of --scenarios x --cases x --speeds x --grid
    axes, crossed with a Latin hypercube of --lhs ranges; --set values on every point. Refuses
    with one line an empty axis, a value given twice, a non-number, --samples < 1, and --set of
    an axis (scenario, case, speed_kmh: use --scenarios, --cases, --speeds)."""
    axes = {SCENARIO: _values(a.scenarios, "--scenarios"), CASE: _values(a.cases, "--cases")}
    base = {}
    for text in a.set or []:
        name, value = _assignment(text, "--set")
        if name in (SCENARIO, CASE, SPEED):
            flag = {SCENARIO: "--scenarios", CASE: "--cases", SPEED: "--speeds"}[name]
            raise SystemExit("--set %s: %s is an axis of the sweep; give it with %s" % (text, name, flag))
        if name in base:
            raise SystemExit("--set %s: %s given twice" % (text, name))
        base[name] = _numbers([value], "--set " + name)[0]
    lhs = {}
    for text in a.lhs or []:
        name, value = _assignment(text, "--lhs")
        lo, sep, hi = value.partition(":")
        if not sep:
            raise SystemExit("--lhs %s: a range LOW:HIGH" % text)
        lo, hi = _numbers([lo, hi], "--lhs " + name)
        lhs[name] = (lo, hi)
    if lhs and a.samples < 1:
        raise SystemExit("--samples %d: at least 1 (the sweep would have no points)" % a.samples)
    if SPEED not in lhs:
        axes[SPEED] = _numbers(_values(a.speeds, "--speeds"), "--speeds")
    for text in a.grid or []:
        name, value = _assignment(text, "--grid")
        if name in axes:
            raise SystemExit("--grid %s: %s given twice" % (text, name))
        axes[name] = _numbers(_values(value, "--grid " + name), "--grid " + name)
    for name in list(base) + list(lhs):
        if name in axes:
            raise SystemExit("%s given twice (grid and --set/--lhs)" % name)
    if not lhs:
        return grid(axes, base)
    samples = latin_hypercube(lhs, a.samples, a.seed)
    out = []
    for g in grid(axes, base):
        for s in samples:
            p = dict(g)
            p.update({k: s[k] for k in lhs})
            out.append(normalise(p))
    return out


def _terminate_as_interrupt() -> None:
    """SIGTERM (a killed job) ends the sweep as a Ctrl-C does: rows kept, engines and unpacked
    FMUs cleaned up, status 130."""
    import signal

    def stop(signum, frame):
        raise KeyboardInterrupt
    try:
        signal.signal(signal.SIGTERM, stop)
    except ValueError:  # not the main thread
        pass


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    _terminate_as_interrupt()
    if argv[:1] == ["optimize"]:
        import vdcs_optimize
        return vdcs_optimize.main(argv[1:])
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog="Point keys: scenario, case, speed_kmh, Component.variable "
                                        "(CrashPlant, AbsController, ActiveSuspension), rail_scale, "
                                        "under_pitch_target_deg. Details: docs/sweeps.md")
    ap.add_argument("--fmus", default=DEFAULT_FMUS, help="folder of the three .fmu files")
    ap.add_argument("--out", default="sweep.csv", help="results table (CSV; .parquet beside it with pyarrow)")
    ap.add_argument("--scenarios", default="full", help="comma-separated: full,offset (default full)")
    ap.add_argument("--cases", default="under_pitch", help="free_rolling,abs,anti_pitch,under_pitch")
    ap.add_argument("--speeds", default="70", help="impact speeds [km/h], comma-separated (default 70)")
    ap.add_argument("--grid", action="append", metavar="NAME=V1,V2,..", help="a grid axis (repeatable)")
    ap.add_argument("--lhs", action="append", metavar="NAME=LOW:HIGH",
                    help="a Latin-hypercube dimension (repeatable); crossed with the grid")
    ap.add_argument("--samples", type=int, default=20, help="Latin-hypercube points (default 20)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--set", action="append", metavar="NAME=VALUE", help="a parameter of every point")
    ap.add_argument("--workers", type=int, help="local processes (default: all cores)")
    ap.add_argument("--scheduler", help="Dask scheduler address (e.g. tcp://host:8786): run on that cluster")
    ap.add_argument("--local-cluster", type=int, metavar="N",
                    help="start a Dask LocalCluster of N one-thread worker processes here and run on it")
    ap.add_argument("--engine", choices=ENGINES, default=DEFAULT_ENGINE,
                    help="rust: the study binary's batch mode (default); fmpy: fmpy in Python")
    ap.add_argument("--engine-bin", help="the study binary of the rust engine (default target/release/study)")
    ap.add_argument("--controller-fmu", help="a user's FMI 2.0 CS FMU in place of one of our controllers")
    ap.add_argument("--replaces", choices=[fs.ABS, fs.SUSPENSION], default=fs.ABS,
                    help="which controller it replaces (default abs)")
    ap.add_argument("--mapping", help="its coupling: lines `from.var -> to.var`, `set comp.var = value`")
    ap.add_argument("--step", type=float, default=fs.STEP, help="communication step [s]")
    ap.add_argument("--t-end", type=float, help="fixed end time instead of the rest rule")
    ap.add_argument("--t-max", type=float, default=fs.REST_T_MAX)
    ap.add_argument("--point-timeout", type=float, default=POINT_TIMEOUT, metavar="S",
                    help="wall-time limit of one point [s] (default %g); its row says when it expired"
                         % POINT_TIMEOUT)
    ap.add_argument("--retry-failed", action="store_true", help="rerun points whose row has an error")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--dry-run", action="store_true", help="list the points and exit")
    a = ap.parse_args(argv)
    points = points_from_args(a)
    if a.dry_run:
        for p in points:
            print(json.dumps(p))
        return 0
    settings = run_settings(a.step, a.t_end, a.t_max, wall_s=a.point_timeout)
    if a.mapping and not a.controller_fmu:
        raise SystemExit("--mapping goes with --controller-fmu")
    try:
        controller = Controller(a.controller_fmu, a.replaces, a.mapping) if a.controller_fmu else None
    except ValueError as e:
        raise SystemExit(str(e))
    if a.scheduler and a.local_cluster:
        raise SystemExit("--scheduler or --local-cluster, not both")
    cluster = client = None
    scheduler = a.scheduler
    if a.local_cluster:
        from distributed import Client, LocalCluster
        cluster = LocalCluster(n_workers=a.local_cluster, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        scheduler = client = Client(cluster)
    try:
        rows = run_sweep(points, a.fmus, a.out, workers=a.workers, scheduler=scheduler, settings=settings,
                         retry_failed=a.retry_failed, progress=not a.no_progress, engine=a.engine,
                         controller=controller, binary=a.engine_bin)
    except KeyboardInterrupt:  # run_sweep said how to resume; no traceback for a Ctrl-C
        return 130
    except ValueError as e:  # a refused --out, point or setting: one line, no traceback
        raise SystemExit("vdcs_sweep: %s" % e)
    finally:
        if client is not None:
            client.close()
            cluster.close()
    return 1 if any(r.get(ERROR) for r in rows) else 0


if __name__ == "__main__":
    # Run as the module `vdcs_sweep`, not `__main__`: the tasks sent to worker processes and Dask
    # workers must name functions those import from the module file, not pickle them by value.
    import vdcs_sweep
    sys.exit(vdcs_sweep.main())
