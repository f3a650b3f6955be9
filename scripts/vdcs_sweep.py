#!/usr/bin/env python3
"""Parameter sweeps of the coupled crash co-simulation, on all local cores or a Dask cluster.

Every point of a sweep is one full run of the study (scripts/fmpy_study.py:
the case's FMUs coupled with fmpy's FMU2Slave, the initial speed solved for
the nominal impact speed at t = 1.5 s, run until the car is at rest) with
some FMU parameters changed. Points come from a grid, a Latin hypercube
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
  ActiveSuspension.target_pitch = -x deg, target_pitch_gain = 0 and
  target_pitch_gain_high = 0 (no speed schedule, no knee) and
  target_pitch_min lowered to -x deg if x is beyond it.

An explicit `Component.variable` wins over a convenience key that sets the
same variable. Parameters of an FMU the case does not use are recorded but
have no effect (e.g. ActiveSuspension.* in the `abs` case).

Points that differ only in the rails' force-deformation curves (rail_scale, rail_upper_*,
rail_lower_*) share one initial-speed solve -- the rails act only after first contact -- and
the cluster or pool runs their crash runs once the solve is done; every crash run still checks
its impact speed and time as the study does.

Local runs use every core (a process pool, one study per process); given a
Dask scheduler address the points run on that cluster's workers: this
module and fmpy_study.py are uploaded to them, the .fmu files are scattered
to them once as bytes (each worker process unpacks them into its own temp
dir), and fmpy drives each point there. Nothing relies on the repository
being present on the workers, but they need fmpy (and numpy) installed.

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

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)

import fmpy_study as fs  # noqa: E402

# ---- points ----
SCENARIO, CASE, SPEED = "scenario", "case", "speed_kmh"
RAIL_SCALE, UNDER_PITCH_TARGET = "rail_scale", "under_pitch_target_deg"
CONVENIENCE = (RAIL_SCALE, UNDER_PITCH_TARGET)
DEFAULT_POINT = {SCENARIO: "full", CASE: "under_pitch", SPEED: 70.0}
# The FMUs' model identifiers and the study's component names.
COMPONENTS = {"CrashPlant": fs.PLANT, "AbsController": fs.ABS, "ActiveSuspension": fs.SUSPENSION,
              fs.PLANT: fs.PLANT, fs.ABS: fs.ABS, fs.SUSPENSION: fs.SUSPENSION}
# Set by the study for every run; a sweep over them would be overwritten or break the solve.
RESERVED = {(fs.PLANT, fs.P_SCENARIO), (fs.PLANT, fs.P_V0), (fs.PLANT, fs.P_D0),
            (fs.SUSPENSION, fs.AS_MODE), (fs.SUSPENSION, fs.AS_IMPACT_SPEED)}

# ---- the table ----
KEY, ERROR = "key", "error"
RESULT_COLUMNS = fs.STUDY_COLUMNS + ["v0", "d0", "solver_evaluations", "impact_time", "impact_speed",
                                     "end_time", "came_to_rest"]
INFO_COLUMNS = [ERROR, "seconds", "cpu_seconds", "solve_seconds", "worker", "fmus"]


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
    """Identity of a point's result: its parameters and the run settings (not the FMUs)."""
    text = json.dumps({"point": normalise(point), "settings": settings}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def run_settings(step=1e-3, t_end=None, t_max=fs.REST_T_MAX, zero_first=False):
    return {"step": float(step), "t_end": None if t_end is None else float(t_end), "t_max": float(t_max),
            "zero_first": bool(zero_first)}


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
        out[comp + "." + var] = float(value)
    return sorted(out.items())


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

    def __init__(self, study, params):
        self.study, self.params = study, params
        self.units, self.replacement = study.units, study.replacement
        self.built = []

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
        try:
            super().__init__(*args)
        except Exception:
            self.free()
            raise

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
# the barrier, and first contact is the bumper's, before any rail force). fmpy_study.run checks
# the impact speed and time of every crash run, so a wrong sharing could not pass unnoticed.
CRASH_ONLY = re.compile(r"^plant\.rail_(upper|lower)_(k\d+|d\d+|stages)$")


def solve_key(point, params, settings):
    """What the initial-speed solve of a point depends on."""
    shared = [(n, v) for n, v in params if not CRASH_ONLY.match(n)]
    return json.dumps([point[SCENARIO], point[CASE], point[SPEED], shared, settings["step"],
                       settings["zero_first"]])


def solve_point(study, point, settings):
    """The initial conditions of a point: {v0, d0, solver_evaluations, error}."""
    point = normalise(point)
    t0 = time.perf_counter()
    variant = None
    try:
        variant = Variant(study, overrides(study, point))
        v0, d0, n = fs.solve_case(variant, point[SCENARIO], point[CASE], point[SPEED], settings["step"],
                                  settings["zero_first"])
        return {"v0": v0, "d0": d0, "solver_evaluations": n, ERROR: "", "seconds": time.perf_counter() - t0}
    except Exception as e:
        return {ERROR: "%s: %s" % (type(e).__name__, e)}
    finally:
        if variant is not None:
            variant.cleanup()


def evaluate(study, point, settings, solution=None):
    """One point: its row (parameters, metrics, error). Never raises for a failing run.
    `solution`: the point's initial conditions from solve_point (else solved here)."""
    point = normalise(point)
    row = dict(point)
    row[KEY] = point_key(point, settings)
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        if solution is not None and solution[ERROR]:
            raise RuntimeError("initial-speed solve: " + solution[ERROR])
        given = {} if solution is None else {"v0": solution["v0"], "d0": solution["d0"]}
        variant = Variant(study, overrides(study, point))
        try:
            r = fs.run(variant, point[SCENARIO], point[CASE], point[SPEED], h=settings["step"],
                       t_end=settings["t_end"], t_max=settings["t_max"], zero_first=settings["zero_first"],
                       **given)
        finally:
            variant.cleanup()
        if solution is not None:
            r["solver_evaluations"] = solution["solver_evaluations"]
            row["solve_seconds"] = solution["seconds"]  # shared by the points of its group
        row.update({c: r[c] for c in RESULT_COLUMNS})
        row[ERROR] = ""
    except Exception as e:  # the point's failure goes into its row, the sweep goes on
        row[ERROR] = "%s: %s" % (type(e).__name__, e)
    # The crash run's wall and CPU time (the solve is timed apart: it may serve several points).
    row["seconds"] = time.perf_counter() - t0
    row["cpu_seconds"] = time.process_time() - c0
    row["worker"] = "%s:%d" % (socket.gethostname(), os.getpid())
    return row


# ---- the FMUs, per process ----
FMU_NAMES = (fs.PLANT_FMU, fs.ABS_FMU, fs.SUSPENSION_FMU)


def bundle(fmus_dir):
    """The three .fmu files as bytes, with a digest naming them: what a remote worker gets."""
    blobs = {}
    for name in FMU_NAMES:
        with open(os.path.join(fmus_dir, name), "rb") as f:
            blobs[name] = f.read()
    return {"digest": fmus_digest(blobs), "files": blobs}


def fmus_digest(blobs):
    h = hashlib.sha256()
    for name in sorted(blobs):
        h.update(name.encode() + b"\0" + hashlib.sha256(blobs[name]).digest())
    return h.hexdigest()[:16]


class _Cache:
    """This process's studies by FMU digest: the FMUs are unpacked once per worker process,
    not once per point. Lives in the worker process only (a task's state is its arguments)."""

    def __init__(self):
        self.studies = {}
        self.dirs = []
        atexit.register(self.close)

    def get(self, fmus):
        digest = fmus["digest"]
        s = self.studies.get(digest)
        if s is None:
            d = tempfile.mkdtemp(prefix="vdcs_sweep_%s_" % digest)
            self.dirs.append(d)
            for name, data in fmus["files"].items():
                with open(os.path.join(d, name), "wb") as f:
                    f.write(data)
            s = self.studies[digest] = fs.Study(d)
        return s

    def close(self):
        for s in self.studies.values():
            s.close()
        for d in self.dirs:
            shutil.rmtree(d, ignore_errors=True)
        self.studies, self.dirs = {}, []


_CACHE = _Cache()


def remote_solve(point, settings, fmus):
    """A Dask task: `fmus` is the scattered bundle."""
    return solve_point(_CACHE.get(fmus), point, settings)


def remote_point(point, settings, fmus, solution=None):
    """A Dask task: `fmus` is the scattered bundle, `solution` the result of remote_solve."""
    row = evaluate(_CACHE.get(fmus), point, settings, solution)
    row["fmus"] = fmus["digest"]
    return row


_LOCAL = {}


def _local_init(fmus_dir):
    _LOCAL["study"] = fs.Study(fmus_dir)
    _LOCAL["digest"] = fmus_digest({n: open(os.path.join(fmus_dir, n), "rb").read() for n in FMU_NAMES})
    atexit.register(_LOCAL["study"].close)


def local_solve(point, settings):
    return solve_point(_LOCAL["study"], point, settings)


def local_point(point, settings, solution=None):
    row = evaluate(_LOCAL["study"], point, settings, solution)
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
    if col in (KEY, ERROR, SCENARIO, CASE, "worker", "fmus"):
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


class Table:
    """The results file, appended one row at a time (flushed: a killed sweep loses at most
    the row being written)."""

    def __init__(self, path, cols):
        self.path, self.cols = path, cols
        header, self.rows = read_table(path)
        if header is not None and header != cols:
            if set(header) != set(cols):
                raise ValueError("%s holds another sweep (columns %s); choose another --out"
                                 % (path, ",".join(header)))
            self.cols = header
        d = os.path.dirname(os.path.abspath(path))
        os.makedirs(d, exist_ok=True)
        if header is None:
            with open(path, "w", newline="") as f:
                csv.writer(f).writerow(self.cols)
        else:  # drop a torn last line before appending after it
            with open(path, "rb+") as f:
                data = f.read()
                if data and not data.endswith(b"\n"):
                    f.truncate(data.rfind(b"\n") + 1)
        self.f = open(path, "a", newline="")
        self.w = csv.writer(self.f)

    def append(self, row):
        self.w.writerow([_cell(row.get(c)) for c in self.cols])
        self.f.flush()
        self.rows.append({c: _typed(c, _cell(row.get(c))) for c in self.cols})

    def close(self):
        self.f.close()

    def finish(self, keys):
        """Rewrite the file with one row per point (the last one written), in `keys` order;
        rows of other keys (an earlier sweep into the same file) follow."""
        last = {}
        for r in self.rows:
            last[r[KEY]] = r
        order = [k for k in keys if k in last] + [k for k in last if k not in set(keys)]
        tmp = self.path + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(self.cols)
            for k in order:
                w.writerow([_cell(last[k].get(c)) for c in self.cols])
        os.replace(tmp, self.path)
        return [last[k] for k in order]


def write_parquet(csv_path, rows, cols):
    """Parquet beside the CSV when pyarrow is installed; returns its path or None."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return None
    data = {c: [r.get(c) for r in rows] for c in cols}
    out = os.path.splitext(csv_path)[0] + ".parquet"
    pq.write_table(pa.table(data), out)
    return out


# ---- progress ----
class Progress:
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
            sys.stderr.write("\r%d/%d points, %.2f points/s, %d failed" % (self.n, self.total, rate, self.failed)
                             + end)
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


def _inline(groups, settings, fmus_dir):
    study = fs.Study(fmus_dir)
    digest = bundle(fmus_dir)["digest"]
    try:
        for rep, pts in groups:
            sol = solve_point(study, rep, settings)
            for p in pts:
                row = evaluate(study, p, settings, sol)
                row["fmus"] = digest
                yield row
    finally:
        study.close()


def _processes(groups, settings, fmus_dir, workers):
    import concurrent.futures as cf
    import multiprocessing as mp
    # spawn: no fork of a process that may hold threads (tqdm's monitor, a Dask client).
    ex = cf.ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn"),
                                initializer=_local_init, initargs=(fmus_dir,))
    pending = {ex.submit(local_solve, rep, settings): (None, pts) for rep, pts in groups}
    try:
        while pending:
            done, _ = cf.wait(pending, return_when=cf.FIRST_COMPLETED)
            for fut in done:
                point, pts = pending.pop(fut)
                if point is None:  # a solve: its points can run now
                    try:
                        sol = fut.result()
                    except Exception as e:  # a worker process died
                        sol = {ERROR: "%s: %s" % (type(e).__name__, e)}
                    for p in pts:
                        pending[ex.submit(local_point, p, settings, sol)] = (p, None)
                else:
                    try:
                        yield fut.result()
                    except Exception as e:
                        yield _failed(point, settings, e)
    finally:
        ex.shutdown(wait=True, cancel_futures=True)


def _dask(groups, settings, fmus_dir, scheduler):
    from distributed import Client, as_completed
    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        # The workers import this code from the uploaded files, not from a repository.
        client.upload_file(os.path.join(HERE, "fmpy_study.py"))
        client.upload_file(os.path.abspath(__file__))
        fmus = client.scatter(bundle(fmus_dir), broadcast=True)
        futures, points = [], {}
        for rep, pts in groups:
            # The cluster's own dependency tracking: a point's run waits for its group's solve.
            sol = client.submit(remote_solve, rep, settings, fmus, pure=False)
            for p in pts:
                f = client.submit(remote_point, p, settings, fmus, sol, pure=False)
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


def _failed(point, settings, e):
    row = dict(normalise(point))
    row[KEY] = point_key(point, settings)
    row[ERROR] = "%s: %s" % (type(e).__name__, e)
    return row


def run_sweep(points, fmus_dir, out, workers=None, scheduler=None, settings=None, retry_failed=False,
              progress=True, log=None):
    """Run every point not yet in `out` and return the table (one typed dict per point, in the
    points' order). workers: local processes (default: every core; 1 = in this process);
    scheduler: a Dask scheduler address or distributed.Client (then `workers` is ignored)."""
    log = log or (lambda s: print(s, file=sys.stderr))
    settings = settings or run_settings()
    points = [normalise(p) for p in points]
    study = fs.Study(fmus_dir)  # validates every point before anything runs
    try:
        for p in points:
            check_point(study, p)
        solve_keys = {point_key(p, settings): solve_key(p, overrides(study, p), settings) for p in points}
    finally:
        study.close()
    keys = [point_key(p, settings) for p in points]
    if len(set(keys)) != len(keys):
        raise ValueError("the sweep holds the same point twice")
    table = Table(out, columns(points))
    # A row counts only if it was computed with these very FMU files: after a rebuild with other
    # physics the points run again (and their new rows replace the old ones).
    digest = bundle(fmus_dir)["digest"]
    done = {r[KEY] for r in table.rows if r.get("fmus") == digest and (not retry_failed or not r.get(ERROR))}
    stale = len({r[KEY] for r in table.rows if r.get("fmus") != digest} & set(keys))
    if stale:
        log("sweep: %d rows of %s were computed with other FMUs; those points run again" % (stale, out))
    todo = [p for p, k in zip(points, keys) if k not in done]
    groups = {}
    for p in todo:
        groups.setdefault(solve_keys[point_key(p, settings)], (p, []))[1].append(p)
    groups = list(groups.values())
    where = ("Dask cluster %s" % getattr(getattr(scheduler, "scheduler", None), "address", scheduler)) if scheduler is not None else \
        "%d local process%s" % (workers or default_workers(), "" if (workers or default_workers()) == 1 else "es")
    log("sweep: %d points, %d already in %s, %d to run (%d initial-speed solves) on %s"
        % (len(points), len(points) - len(todo), out, len(todo), len(groups), where))
    bar = Progress(len(todo), progress)
    t0 = time.perf_counter()
    try:
        if not todo:
            rows = iter(())
        elif scheduler is not None:
            rows = _dask(groups, settings, fmus_dir, scheduler)
        elif (workers or default_workers()) == 1:
            rows = _inline(groups, settings, fmus_dir)
        else:
            rows = _processes(groups, settings, fmus_dir, min(workers or default_workers(), len(todo)))
        for row in rows:
            if not row.get("fmus"):  # a task the cluster lost: no worker said which FMUs it had
                row["fmus"] = digest
            table.append(row)
            bar.update(row)
    except KeyboardInterrupt:
        bar.close()
        table.close()
        log("interrupted after %d of %d points; run the same sweep again to resume" % (bar.n, len(todo)))
        raise
    bar.close()
    wall = time.perf_counter() - t0
    table.close()
    final = table.finish(keys)
    pq = write_parquet(out, final, table.cols)
    failed = sum(1 for r in final if r.get(ERROR))
    if todo:
        log("ran %d points in %.1f s: %.3f points/s, %d failed" % (len(todo), wall, len(todo) / wall, bar.failed))
    log("wrote %s%s (%d rows, %d with an error)" % (out, " and " + pq if pq else "", len(final), failed))
    want = set(keys)
    return [r for r in final if r[KEY] in want]


# ---- command line ----
def _values(text):
    return [x.strip() for x in text.split(",") if x.strip()]


def _assignment(text, flag):
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise argparse.ArgumentTypeError("%s wants NAME=VALUES, not %r" % (flag, text))
    return name.strip(), value.strip()


def points_from_args(a):
    axes = {SCENARIO: _values(a.scenarios), CASE: _values(a.cases)}
    base = {}
    for text in a.set or []:
        name, value = _assignment(text, "--set")
        base[name] = value
    lhs = {}
    for text in a.lhs or []:
        name, value = _assignment(text, "--lhs")
        lo, sep, hi = value.partition(":")
        if not sep:
            raise SystemExit("--lhs %s: a range LOW:HIGH" % text)
        lhs[name] = (float(lo), float(hi))
    if SPEED not in lhs:
        axes[SPEED] = [float(x) for x in _values(a.speeds)]
    for text in a.grid or []:
        name, value = _assignment(text, "--grid")
        axes[name] = [float(x) for x in _values(value)]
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


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog="Point keys: scenario, case, speed_kmh, Component.variable "
                                        "(CrashPlant, AbsController, ActiveSuspension), rail_scale, "
                                        "under_pitch_target_deg. Details: docs/sweeps.md")
    ap.add_argument("--fmus", default=os.path.join(HERE, "..", "fmus"), help="folder of the three .fmu files")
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
    ap.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    ap.add_argument("--t-end", type=float, help="fixed end time instead of the rest rule")
    ap.add_argument("--t-max", type=float, default=fs.REST_T_MAX)
    ap.add_argument("--retry-failed", action="store_true", help="rerun points whose row has an error")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--dry-run", action="store_true", help="list the points and exit")
    a = ap.parse_args(argv)
    points = points_from_args(a)
    if a.dry_run:
        for p in points:
            print(json.dumps(p))
        return 0
    settings = run_settings(a.step, a.t_end, a.t_max)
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
                         retry_failed=a.retry_failed, progress=not a.no_progress)
    except KeyboardInterrupt:  # run_sweep said how to resume; no traceback for a Ctrl-C
        return 130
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
