"""Tune VDCS parameters against an objective with Optuna, on the sweep's engines and clusters.

`vdcs-optimize ...` (or `vdcs-sweep optimize ...`): every trial is a set of parameter
values (any sweep key: Component.variable, rail_scale, under_pitch_target_deg), run at every
scenario x case x speed given, as one sweep (vdcs_crash.sweep: the same engines, local
processes or a Dask cluster, the same results table). The objective and the constraints are
expressions of a point's metrics, aggregated over the points of a trial:

    vdcs-optimize --storage results/opt.db --out results/opt.csv \\
        --scenarios full,offset --cases under_pitch --speeds 55,70,85 \\
        --param ActiveSuspension.target_pitch_gain=0:0.01 \\
        --objective "max_pitch_deg + 0.1 * max_yaw_deg" \\
        --constraint "max_deformation_m - free_rolling_max_deformation_m" --trials 40

Names in expressions: the metric columns of the sweep table (max_pitch_deg, max_yaw_deg, ...,
impact_speed), speed_kmh, and free_rolling_<metric>: that metric of the free-rolling car at the
point's scenario and speed (run once). A constraint is feasible when <= 0 at every point.

Resumable: the trials live in the SQLite storage (Optuna's RDB storage) and the points in the
sweep table; running the same command again continues up to --trials complete trials, reruns
the trials a killed run left unfinished (their finished points are read from the table), and
computes no point twice.
"""

from __future__ import annotations

import argparse
import ast
import json
import math
import os
import sys
import time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Callable, Optional, cast

from . import extras, figures, locate

if TYPE_CHECKING:
    import optuna
from . import fmpy_master as fs
from . import sweep as vs
from .sweep.cli import _values

FREE = "free_rolling_"
FUNCTIONS = {"abs": abs, "max": max, "min": min, "sqrt": math.sqrt, "exp": math.exp, "log": math.log}
NUMERIC = [c for c in vs.RESULT_COLUMNS if c != "came_to_rest"]


class Expression:
    """An arithmetic expression of a point's metrics, checked when given, not when first used."""

    def __init__(self, text: str, names: list[str]) -> None:
        self.text = text
        try:
            tree = ast.parse(text, mode="eval")
        except SyntaxError as e:
            raise ValueError("expression %r: %s" % (text, e.msg))
        allowed = set(names) | set(FUNCTIONS)
        for node in ast.walk(tree):
            if isinstance(node, ast.Name) and node.id not in allowed:
                raise ValueError("expression %r: unknown name %r (metrics: %s; free_rolling_<metric>; "
                                 "functions: %s)" % (text, node.id, ", ".join(NUMERIC), ", ".join(FUNCTIONS)))
            if isinstance(node, (ast.Attribute, ast.Subscript, ast.Lambda, ast.Call)) and not (
                    isinstance(node, ast.Call) and isinstance(node.func, ast.Name)):
                raise ValueError("expression %r: only names, numbers, operators and %s"
                                 % (text, ", ".join(FUNCTIONS)))
        self.code = compile(tree, "<%s>" % text, "eval")
        self.names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}

    def __call__(self, values: dict[str, float]) -> float:
        return float(eval(self.code, {"__builtins__": {}}, dict(FUNCTIONS, **values)))


def parse_param(text: str) -> tuple[str, float, float, bool]:
    """NAME=LOW:HIGH or NAME=LOW:HIGH:log -> (name, low, high, log)."""
    name, sep, rng = text.partition("=")
    parts = rng.split(":")
    if not sep or len(parts) not in (2, 3) or (len(parts) == 3 and parts[2] != "log"):
        raise ValueError("--param %r: NAME=LOW:HIGH or NAME=LOW:HIGH:log" % text)
    lo, hi = float(parts[0]), float(parts[1])
    if not lo < hi:
        raise ValueError("--param %r: LOW < HIGH" % text)
    if len(parts) == 3 and lo <= 0.0:
        raise ValueError("--param %r: a log range needs LOW > 0" % text)
    return name.strip(), lo, hi, len(parts) == 3


class Problem:
    """What a trial runs and how it is scored."""

    def __init__(self, scenarios: Sequence[str], cases: Sequence[str], speeds: Sequence[float | str],
                 space: Sequence[tuple[str, float, float, bool]], objective: str, constraints: Sequence[str] = (),
                 aggregate: str = "mean", fixed: Optional[dict[str, Any]] = None) -> None:
        if aggregate not in ("mean", "max"):
            raise ValueError("aggregate %r: mean or max" % aggregate)
        if not space:
            raise ValueError("nothing to tune: give at least one --param")
        self.scenarios, self.cases, self.speeds = list(scenarios), list(cases), [float(s) for s in speeds]
        self.space, self.aggregate, self.fixed = list(space), aggregate, dict(fixed or {})
        names = NUMERIC + [vs.SPEED] + [FREE + c for c in fs.STUDY_COLUMNS]
        self.objective = Expression(objective, names)
        self.constraints = [Expression(c, names) for c in constraints]
        self.needs_baseline = any(n.startswith(FREE) for e in [self.objective] + self.constraints for n in e.names)

    def points(self, params: dict[str, Any]) -> list[dict[str, Any]]:
        base = dict(self.fixed, **params)
        return vs.grid({vs.SCENARIO: self.scenarios, vs.CASE: self.cases, vs.SPEED: self.speeds}, base)

    def baseline_points(self) -> list[dict[str, Any]]:
        if not self.needs_baseline:
            return []
        return vs.grid({vs.SCENARIO: self.scenarios, vs.SPEED: self.speeds}, dict(self.fixed, case="free_rolling"))

    def score(self, rows: list[dict[str, Any]], baseline: dict[tuple[str, float], dict[str, Any]]
              ) -> tuple[Optional[float], Optional[list[float]], str]:
        """(objective, [constraints], error) of one trial's rows."""
        failed = [r for r in rows if r[vs.ERROR]]
        if failed:
            return None, None, "%d of %d points failed, e.g. %s" % (len(failed), len(rows), failed[0][vs.ERROR])
        values: list[float] = []
        cons: list[list[float]] = [[] for _ in self.constraints]
        for r in rows:
            names = {c: float(r[c]) for c in NUMERIC}
            names[vs.SPEED] = r[vs.SPEED]
            if self.needs_baseline:
                b = baseline[(r[vs.SCENARIO], r[vs.SPEED])]
                if b[vs.ERROR]:
                    return None, None, "free-rolling run failed: " + b[vs.ERROR]
                names.update({FREE + c: float(b[c]) for c in fs.STUDY_COLUMNS})
            values.append(self.objective(names))
            for out, c in zip(cons, self.constraints):
                out.append(c(names))
        agg: Callable[[list[float]], float] = max if self.aggregate == "max" else (lambda v: sum(v) / len(v))
        return agg(values), [max(c) for c in cons], ""


def _constraints(trial: optuna.trial.FrozenTrial) -> Sequence[float]:
    """The constraints a trial saved (older Optuna asks the sampler's constraints_func)."""
    cons: Sequence[float] = trial.user_attrs.get("constraints", [])
    return cons


def _NEW_CONSTRAINTS() -> bool:
    import optuna
    return hasattr(optuna.trial.Trial, "set_constraint")


def open_study(storage: str, name: str, seed: int, startup: int = 10) -> optuna.Study:
    """The Optuna study in its SQLite file, created or continued. Trials a killed run left
    RUNNING are marked failed and queued again with the same parameters."""
    import optuna
    from optuna.trial import TrialState
    url = storage if "://" in storage else "sqlite:///" + os.path.abspath(storage)
    optuna.logging.set_verbosity(optuna.logging.WARNING)  # a line per trial would break the bar
    d = os.path.dirname(os.path.abspath(storage)) if "://" not in storage else None
    if d:
        os.makedirs(d, exist_ok=True)
    # A fresh seed per session: the same seed again would redraw the first session's random trials.
    probe = optuna.load_study(study_name=name, storage=url) if _exists(url, name) else None
    done = len(probe.trials) if probe else 0
    # Optuna 5 reads the constraints a trial sets itself; older ones ask a function for them.
    old: dict[str, Any] = {} if _NEW_CONSTRAINTS() else {"constraints_func": _constraints}
    sampler = optuna.samplers.TPESampler(seed=seed + done, n_startup_trials=startup, **old)
    rdb = optuna.storages.RDBStorage(url)
    study = optuna.create_study(study_name=name, storage=rdb, direction="minimize", sampler=sampler,
                                load_if_exists=True)
    for t in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        rdb.set_trial_state_values(t._trial_id, state=TrialState.FAIL)
        study.enqueue_trial(t.params, user_attrs={"requeued_from": t.number})
    return study


def _exists(url: str, name: str) -> bool:
    import optuna
    try:
        return any(s.study_name == name for s in optuna.get_all_study_summaries(storage=url))
    except Exception:
        return False


def complete(study: optuna.Study) -> list[optuna.trial.FrozenTrial]:
    from optuna.trial import TrialState
    return [t for t in study.get_trials(deepcopy=False) if t.state == TrialState.COMPLETE]


def best_feasible(study: optuna.Study) -> Optional[optuna.trial.FrozenTrial]:
    """The complete trial of least objective whose constraints are all <= 0 (Optuna's own
    best_trial ignores the constraints)."""
    ok = [t for t in complete(study) if all(c <= 0.0 for c in t.user_attrs.get("constraints", []))]
    return min(ok, key=lambda t: (t.value, t.number)) if ok else None


def run_trials(study: optuna.Study, problem: Problem, fmus_dir: str, out: str, trials: int, batch: int = 1,
               sweep: Optional[dict[str, Any]] = None, log: Optional[Callable[[str], None]] = None,
               progress: bool = True,
               stop: Optional[Callable[[], bool]] = None) -> Optional[optuna.trial.FrozenTrial]:
    """Run trials until `study` has `trials` complete ones, `batch` trials per sweep (their
    points run in parallel on the sweep's workers or cluster). sweep: keyword arguments of
    vdcs_crash.sweep.run_sweep (engine, workers, scheduler, settings, controller, binary); stop: says
    whether an interrupt was seen (checked before and after every sweep of trials)."""
    import optuna
    from optuna.trial import TrialState
    log = log or (lambda s: print(s, file=sys.stderr))
    sweep = dict(sweep or {})
    dists: dict[str, optuna.distributions.BaseDistribution] = {
        n: optuna.distributions.FloatDistribution(lo, hi, log=lg) for n, lo, hi, lg in problem.space}
    todo = trials - len(complete(study))
    bar = _bar(max(todo, 0), progress)
    baseline_pts = problem.baseline_points()
    quiet: Callable[[str], None] = lambda s: None  # the trial bar is the progress; the sweep's lines would flood it

    def check() -> None:
        if stop is not None and stop():
            raise KeyboardInterrupt
    while len(complete(study)) < trials:
        check()
        n = min(batch, trials - len(complete(study)))
        asked = [study.ask(dists) for _ in range(n)]
        per_trial = [problem.points(t.params) for t in asked]
        points = [p for pts in per_trial for p in pts]
        unique = {vs.point_key(p, sweep.get("settings") or vs.run_settings()): p for p in points + baseline_pts}
        rows = vs.run_sweep(list(unique.values()), fmus_dir, out, progress=False, log=quiet, **sweep)
        check()
        by_key = {r[vs.KEY]: r for r in rows}
        settings = sweep.get("settings") or vs.run_settings()
        baseline = {(p[vs.SCENARIO], p[vs.SPEED]): by_key[vs.point_key(p, settings)] for p in baseline_pts}
        for t, pts in zip(asked, per_trial):
            value, cons, error = problem.score([by_key[vs.point_key(p, settings)] for p in pts], baseline)
            if error:
                t.set_user_attr("error", error)
                study.tell(t, state=TrialState.FAIL)
                log("trial %d failed: %s" % (t.number, error))
            else:
                t.set_user_attr("constraints", cons)
                if _NEW_CONSTRAINTS():
                    for i, c in enumerate(cons or []):
                        t.set_constraint(problem.constraints[i].text or str(i), c)
                study.tell(t, value)
            bar.update(1)
            best = best_feasible(study)
            if best is not None:
                bar.set_postfix(best=round(cast(float, best.value), 4), refresh=False)
    bar.close()
    return best_feasible(study)


class _Counter:
    """A one-line counter when tqdm is missing (or no bar is wanted)."""

    def __init__(self, total: int, enabled: bool) -> None:
        self.total, self.n, self.enabled, self.t0 = total, 0, enabled, time.perf_counter()

    def update(self, k: int) -> None:
        self.n += k
        if self.enabled:
            rate = self.n / max(time.perf_counter() - self.t0, 1e-9)
            eta = (self.total - self.n) / rate if rate > 0 else float("inf")
            sys.stderr.write("\r%d/%d trials, %.2f trials/s, %.0f s left" % (self.n, self.total, rate, eta))
            sys.stderr.flush()

    def set_postfix(self, **kw: Any) -> None:
        pass

    def close(self) -> None:
        if self.enabled and self.n:
            sys.stderr.write("\n")


def _bar(total: int, enabled: bool) -> Any:
    """A tqdm bar of trials, else a _Counter (same update, set_postfix, close)."""
    if enabled:
        try:
            from tqdm import tqdm
            return tqdm(total=total, unit="trial", dynamic_ncols=True)
        except ImportError:
            pass
    return _Counter(total, enabled)


def defaults(fmus_dir: str, names: list[str]) -> dict[str, float]:
    """The FMUs' start values of Component.variable parameters."""
    s = fs.Study(fmus_dir)
    try:
        out: dict[str, float] = {}
        for name in names:
            comp, _, var = name.partition(".")
            unit = s.units.get(vs.COMPONENTS.get(comp, ""))  # "" names no component
            v = unit.vars.get(var) if unit else None
            if v is None or v.start is None:
                raise ValueError("%s: no start value (only Component.variable parameters have one)" % name)
            out[name] = float(v.start)
        return out
    finally:
        s.close()


def study_flags(fmus_dir: str, params: dict[str, Any], controller: Optional[vs.Controller] = None) -> list[str]:
    """The `--set comp.var=value` flags that give the study binary these parameters."""
    s = fs.Study(fmus_dir, *(controller.study_args() if controller else ()))
    try:
        return ["--set %s=%r" % (n, v) for n, v in vs.overrides(s, vs.normalise(params))]
    finally:
        s.close()


def convergence_plot(study: optuna.Study, path: str, title: str = "") -> str:
    """Objective of every complete trial (crosses: infeasible) and the best feasible so far
    (vdcs_crash.figures.convergence; needs the [plot] extra)."""
    return figures.convergence(complete(study), path, title)


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="vdcs-optimize", description=(__doc__ or "").split("\n\n")[0])
    ap.add_argument("--fmus", help="folder of the three .fmu files (default $%s, or the checkout's fmus/; "
                    "with --fmi 3 their fmi3/ subfolder)" % locate.FMUS_ENV)
    ap.add_argument("--fmi", default="2", metavar="2|3", help="run our FMUs through FMI 2.0 (default) or 3.0")
    ap.add_argument("--storage", default="optimize.db", help="Optuna storage: a SQLite file or an RDB URL")
    ap.add_argument("--study-name", default="vdcs")
    ap.add_argument("--out", help="the points' results table (CSV; default: the storage's name .csv)")
    ap.add_argument("--scenarios", default="full")
    ap.add_argument("--cases", default="under_pitch")
    ap.add_argument("--speeds", default="70", help="impact speeds [km/h], comma-separated")
    ap.add_argument("--param", action="append", required=True, metavar="NAME=LOW:HIGH[:log]",
                    help="a tuned parameter and its range (repeatable)")
    ap.add_argument("--set", action="append", metavar="NAME=VALUE", help="a fixed parameter of every point")
    ap.add_argument("--start", action="append", metavar="NAME=VALUE",
                    help="the first trial's value of a tuned parameter (give all of them)")
    ap.add_argument("--start-defaults", action="store_true",
                    help="the first trial at the FMUs' start values of the tuned Component.variable parameters")
    ap.add_argument("--objective", default="max_pitch_deg", help="expression of a point's metrics")
    ap.add_argument("--constraint", action="append", default=[], help="expression that must be <= 0")
    ap.add_argument("--aggregate", choices=["mean", "max"], default="mean", help="over a trial's points")
    ap.add_argument("--trials", type=int, default=20, help="complete trials wanted in the storage")
    ap.add_argument("--batch", type=int, help="trials per sweep (default: the workers)")
    ap.add_argument("--startup-trials", type=int, default=10, help="random trials before TPE")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--engine", choices=vs.ENGINES, default=vs.DEFAULT_ENGINE)
    ap.add_argument("--engine-bin", help="the study binary of the rust engine (default $%s)" % locate.STUDY_BIN_ENV)
    ap.add_argument("--workers", type=int, help="local processes (default: all cores)")
    ap.add_argument("--scheduler", help="Dask scheduler address")
    ap.add_argument("--local-cluster", type=int, metavar="N")
    ap.add_argument("--controller-fmu")
    ap.add_argument("--replaces", choices=[fs.ABS, fs.SUSPENSION], default=fs.ABS)
    ap.add_argument("--mapping")
    ap.add_argument("--step", type=float, default=fs.STEP)
    ap.add_argument("--plot", help="write the convergence plot (PNG; needs matplotlib)")
    ap.add_argument("--best-json", help="write the best feasible trial here")
    ap.add_argument("--no-progress", action="store_true")
    a = ap.parse_args(argv)
    a.stop = _Interrupt().install()
    try:  # what a run needs, said before any work
        extras.need("optuna", "optimize", "optimize")
        if a.plot:
            extras.need("matplotlib", "plot", "optimize --plot")
    except extras.MissingExtra as e:
        raise SystemExit(str(e)) from None
    try:
        a.fmi = fs.fmi_version(a.fmi)
        a.fmus = locate.fmus_dir(a.fmus, a.fmi)
        fs.check_fmi(fs.study_fmus(a.fmus), a.fmi)
        check_storage(a.storage)
        return _run(a)
    except ValueError as e:
        raise SystemExit("optimize: %s" % e)
    except KeyboardInterrupt:  # as the sweep: no traceback, the trials done are kept
        print("optimize: interrupted; the trials done are in %s: run the same command again to go on"
              % a.storage, file=sys.stderr)
        return 130


# Tables every Optuna RDB storage has.
OPTUNA_TABLES = {"studies", "trials", "version_info"}


def check_storage(storage: str) -> None:
    """Refuse, before any work, a SQLite --storage that is not an Optuna study store: not a
    regular file, not a SQLite database (a corrupt file), or a database with tables of another
    application (Optuna would add its own to it). An absent or empty file is a new store; other
    RDB URLs are left to Optuna."""
    if "://" in storage and not storage.startswith("sqlite:///"):
        return
    path = storage[len("sqlite:///"):] if storage.startswith("sqlite:///") else storage
    if not os.path.exists(path):
        return
    import sqlite3
    import stat
    if not stat.S_ISREG(os.stat(path).st_mode):
        raise ValueError("--storage %s is not a regular file" % path)
    if os.path.getsize(path) == 0:
        return
    with open(path, "rb") as f:
        if f.read(16) != b"SQLite format 3\x00":
            raise ValueError("--storage %s is not a SQLite database: choose another --storage" % path)
    try:
        con = sqlite3.connect("file:%s?mode=ro" % os.path.abspath(path), uri=True)
        try:
            tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        finally:
            con.close()
    except sqlite3.DatabaseError as e:
        raise ValueError("--storage %s is not a readable SQLite database (%s): choose another --storage"
                         % (path, e)) from None
    if tables and not OPTUNA_TABLES <= tables:
        raise ValueError("--storage %s holds tables of another application (%s), not an Optuna study "
                         "store: choose another --storage" % (path, ", ".join(sorted(tables)[:5])))


class _Interrupt:
    """SIGINT and SIGTERM: raised as KeyboardInterrupt at once, and remembered, so that run_trials
    raises it again before the next trial -- sqlite3 turns one that arrives inside a query into an
    OperationalError, which the storage layer may retry and swallow."""

    def __init__(self) -> None:
        self.seen = False

    def __call__(self, signum: int, frame: object) -> None:
        self.seen = True
        raise KeyboardInterrupt

    def install(self) -> Callable[[], bool]:
        import signal
        try:
            signal.signal(signal.SIGINT, self)
            signal.signal(signal.SIGTERM, self)
        except ValueError:  # not the main thread: no handler
            pass
        return lambda: self.seen


def _assignments(texts: Optional[list[str]], flag: str) -> dict[str, float]:
    """NAME=VALUE flags as {name: float}."""
    out: dict[str, float] = {}
    for text in texts or []:
        name, sep, value = text.partition("=")
        if not sep:
            raise ValueError("%s %r: NAME=VALUE" % (flag, text))
        out[name.strip()] = float(value)
    return out


def _run(a: argparse.Namespace) -> int:
    """The optimization of the parsed command line: its trials, then the best feasible one reported."""
    space = [parse_param(p) for p in a.param]
    problem = Problem(_values(a.scenarios, "--scenarios"), _values(a.cases, "--cases"),
                      _values(a.speeds, "--speeds"), space, a.objective,
                      a.constraint, a.aggregate, _assignments(a.set, "--set"))
    controller = vs.Controller(a.controller_fmu, a.replaces, a.mapping) if a.controller_fmu else None
    out = a.out or os.path.splitext(a.storage.split("///")[-1])[0] + ".csv"
    study = open_study(a.storage, a.study_name, a.seed, a.startup_trials)
    start = _assignments(a.start, "--start")
    if a.start_defaults:
        start = dict(defaults(a.fmus, [n for n, *_ in space]), **start)
    if start and not study.trials:
        missing = [n for n, *_ in space if n not in start]
        if missing:
            raise ValueError("--start gives no value for %s" % ", ".join(missing))
        study.enqueue_trial(start)
    cluster: Any = None
    client: Any = None
    scheduler = a.scheduler
    if a.local_cluster and a.scheduler:
        raise ValueError("--scheduler or --local-cluster, not both")
    if a.local_cluster or a.scheduler:
        distributed = extras.need("distributed", "dask", "optimize on a Dask cluster")
    if a.local_cluster:
        Client, LocalCluster = distributed.Client, distributed.LocalCluster
        cluster = LocalCluster(n_workers=a.local_cluster, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        scheduler = client = Client(cluster)
    elif a.scheduler:  # one client for all trials: the code, FMUs and engine are sent once
        scheduler = client = distributed.Client(a.scheduler)
    batch = a.batch or (a.local_cluster or a.workers or (1 if scheduler else vs.default_workers()))
    sweep = {"engine": a.engine, "binary": a.engine_bin, "workers": a.workers, "scheduler": scheduler,
             "settings": vs.run_settings(a.step), "controller": controller, "fmi": a.fmi}
    t0 = time.perf_counter()
    try:
        best = run_trials(study, problem, a.fmus, out, a.trials, batch, sweep, progress=not a.no_progress,
                          stop=getattr(a, "stop", None))
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    print("%d complete trials in %s (%.1f s this run); points in %s"
          % (len(complete(study)), a.storage, time.perf_counter() - t0, out))
    if best is None:
        print("no feasible trial yet")
        return 1
    first = complete(study)[0]
    print("first trial %d: objective %.6g" % (first.number, cast(float, first.value)))
    print("best feasible trial %d: objective %.6g, constraints %s" % (best.number, cast(float, best.value),
                                                                      best.user_attrs.get("constraints")))
    for n, v in best.params.items():
        print("  %s = %r" % (n, v))
    flags = study_flags(a.fmus, best.params, controller)
    fmi_flag = ["--fmi %d" % a.fmi] if a.fmi != 2 else []
    print("the study with these parameters: cargo run --release --bin study -- " + " ".join(fmi_flag + flags))
    if a.best_json:
        with open(a.best_json, "w") as f:
            json.dump({"trial": best.number, "objective": best.value, "params": best.params,
                       "constraints": best.user_attrs.get("constraints"), "study_flags": flags}, f, indent=1)
    if a.plot:
        convergence_plot(study, a.plot, "%s: %s (%s over %d points)" % (a.study_name, a.objective, a.aggregate,
                                                                         len(problem.points({}))))
        print("wrote " + a.plot)
    return 0


if __name__ == "__main__":
    from vdcs_crash.optimize import main as _main
    sys.exit(_main())
