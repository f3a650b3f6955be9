"""The command line of `vdcs-sweep`."""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any, Optional

from .. import extras, locate
from .. import fmpy_master as fs
from .engines import DEFAULT_ENGINE, ENGINES, Controller
from .points import CASE, POINT_TIMEOUT, SCENARIO, SPEED, Point, grid, latin_hypercube, normalise, run_settings
from .run import run_sweep
from .table import ERROR

_DESCRIPTION = "Parameter sweeps of the coupled crash co-simulation, on all local cores or a Dask cluster."

# ---- command line ----
def _values(text: str, flag: str = "--speeds") -> list[str]:
    """The comma-separated values of an axis; refuses an empty list and a value given twice."""
    vals = [x.strip() for x in text.split(",") if x.strip()]
    if not vals:
        raise SystemExit("%s %r: no values (the sweep would have no points)" % (flag, text))
    seen: set[str] = set()
    for v in vals:
        if v in seen:
            raise SystemExit("%s %s: %s given twice (the sweep would run the same point twice)"
                             % (flag, text, v))
        seen.add(v)
    return vals


def _numbers(vals: list[str], flag: str) -> list[float]:
    """Floats of an axis's values, finite and each once; one clear line otherwise."""
    out: list[float] = []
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


def _assignment(text: str, flag: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise SystemExit("%s wants NAME=VALUES, not %r" % (flag, text))
    return name.strip(), value.strip()


def points_from_args(a: argparse.Namespace) -> list[Point]:
    """The points of the command line: the grid of --scenarios x --cases x --speeds x --grid
    axes, crossed with a Latin hypercube of --lhs ranges; --set values on every point. Refuses
    with one line an empty axis, a value given twice, a non-number, --samples < 1, and --set of
    an axis (scenario, case, speed_kmh: use --scenarios, --cases, --speeds)."""
    axes: dict[str, Any] = {SCENARIO: _values(a.scenarios, "--scenarios"), CASE: _values(a.cases, "--cases")}
    base: Point = {}
    for text in a.set or []:
        name, value = _assignment(text, "--set")
        if name in (SCENARIO, CASE, SPEED):
            flag = {SCENARIO: "--scenarios", CASE: "--cases", SPEED: "--speeds"}[name]
            raise SystemExit("--set %s: %s is an axis of the sweep; give it with %s" % (text, name, flag))
        if name in base:
            raise SystemExit("--set %s: %s given twice" % (text, name))
        base[name] = _numbers([value], "--set " + name)[0]
    lhs: dict[str, tuple[float, float]] = {}
    for text in a.lhs or []:
        name, value = _assignment(text, "--lhs")
        lo, sep, hi = value.partition(":")
        if not sep:
            raise SystemExit("--lhs %s: a range LOW:HIGH" % text)
        low, high = _numbers([lo, hi], "--lhs " + name)
        lhs[name] = (low, high)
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
    out: list[Point] = []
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

    def stop(signum: int, frame: object) -> None:
        raise KeyboardInterrupt
    try:
        signal.signal(signal.SIGTERM, stop)
    except ValueError:  # not the main thread
        pass


def main(argv: Optional[list[str]] = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    _terminate_as_interrupt()
    ap = argparse.ArgumentParser(prog="vdcs-sweep", description=_DESCRIPTION,
                                 epilog="Point keys: scenario, case, speed_kmh, Component.variable "
                                        "(CrashPlant, AbsController, ActiveSuspension), rail_scale, "
                                        "under_pitch_target_deg. Details: docs/sweeps.md")
    ap.add_argument("--fmus", help="folder of the three .fmu files (default $%s, or the checkout's fmus/; "
                    "with --fmi 3 their fmi3/ subfolder)" % locate.FMUS_ENV)
    ap.add_argument("--fmi", default="2", metavar="2|3",
                    help="run our FMUs through FMI 2.0 (default) or FMI 3.0 (the FMUs `package` writes into "
                         "fmus/fmi3/); FMUs of the other version are refused")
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
    ap.add_argument("--engine-bin", help="the study binary of the rust engine (default $%s, or the "
                    "checkout's target/release/study)" % locate.STUDY_BIN_ENV)
    ap.add_argument("--controller-fmu", help="a user's FMI 2.0 or 3.0 CS FMU in place of one of our controllers")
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
    try:
        fmi = fs.fmi_version(a.fmi)
    except ValueError as e:
        raise SystemExit("vdcs-sweep: %s" % e) from None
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
    cluster: Any = None
    client: Any = None
    scheduler = a.scheduler
    if a.local_cluster:
        distributed = extras.need("distributed", "dask", "--local-cluster")
        Client, LocalCluster = distributed.Client, distributed.LocalCluster
        cluster = LocalCluster(n_workers=a.local_cluster, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        scheduler = client = Client(cluster)
    try:
        rows = run_sweep(points, locate.fmus_dir(a.fmus, fmi), a.out, workers=a.workers, scheduler=scheduler,
                         settings=settings, retry_failed=a.retry_failed, progress=not a.no_progress, engine=a.engine,
                         controller=controller, binary=a.engine_bin, fmi=fmi)
    except KeyboardInterrupt:  # run_sweep said how to resume; no traceback for a Ctrl-C
        return 130
    except ValueError as e:  # a refused --out, point or setting: one line, no traceback
        raise SystemExit("vdcs-sweep: %s" % e)
    finally:
        if client is not None:
            client.close()
            cluster.close()
    return 1 if any(r.get(ERROR) for r in rows) else 0

