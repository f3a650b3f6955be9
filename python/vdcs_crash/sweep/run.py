"""Running a sweep: in this process, on a local process pool, or on a Dask cluster."""

from __future__ import annotations

import atexit
import os
import sys
import tempfile
import time
from collections.abc import Iterator, Mapping, Sequence
from typing import Any, Callable, Optional

from .. import extras
from .. import fmpy_master as fs
from .. import rules as study_rules
from .engines import (
    DEFAULT_ENGINE,
    ENGINES,
    Controller,
    Engine,
    Params,
    Settings,
    _error,
    engine_bin,
    evaluate,
    make_engine,
    solve_point,
)
from .points import (
    Described,
    Point,
    check_point,
    check_settings,
    normalise,
    overrides,
    point_key,
    run_settings,
    solve_key,
)
from .progress import Progress
from .table import ERROR, KEY, Table, check_parquet_path, check_table_path, columns, write_parquet
from .workers import _local_init, bundle, engine_bundle, local_point, local_solve, remote_point, remote_solve

# A row of the table: a point, its metrics and its error.
Row = dict[str, Any]
# The points that share one initial-speed solve: (the point solved, its parameters), then every
# point of the group with its parameters.
Group = tuple[tuple[Point, Params], list[tuple[Point, Params]]]


# ---- running ----
def default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


class Job:
    """How and where the points run: the engine, the FMUs (and a user's controller), their FMI
    version, the binary."""

    def __init__(self, fmus_dir: str, engine: str = DEFAULT_ENGINE, controller: Optional[Controller] = None,
                 binary: Optional[str] = None, fmi: int = 2) -> None:
        if engine not in ENGINES:
            raise ValueError("engine %r: one of %s" % (engine, ", ".join(ENGINES)))
        self.fmus_dir, self.engine, self.controller, self.fmi = fmus_dir, engine, controller, fmi
        self.binary = engine_bin(binary) if engine == "rust" else None
        self.fmus = bundle(fmus_dir, controller, fmi)
        self.digest = self.fmus["digest"]

    def make(self) -> Engine:
        return make_engine(self.engine, self.fmus_dir, self.controller, self.binary, self.fmi)

    def key(self) -> tuple[Any, ...]:
        """What an engine kept from an earlier sweep must match to serve this one."""
        ctl = self.controller.study_args() if self.controller else None
        return (self.engine, os.path.abspath(self.fmus_dir), self.digest, ctl, self.binary, self.fmi)


# Engines and process pools of this process, kept from one sweep to the next (a series of sweeps,
# as optimize runs them, starts them once); closed at exit.
_KEPT: dict[tuple[Any, ...], tuple[Any, Callable[[Any], Any]]] = {}


def _kept(key: tuple[Any, ...], make: Callable[[], Any], close: Callable[[Any], Any]) -> Any:
    if key not in _KEPT:
        _KEPT[key] = (make(), close)
    return _KEPT[key][0]


def _drop(key: tuple[Any, ...]) -> None:
    if key in _KEPT:
        obj, close = _KEPT.pop(key)
        close(obj)


@atexit.register
def _close_kept() -> None:
    for key in list(_KEPT):
        _drop(key)


def _inline(groups: list[Group], settings: Settings, job: Job) -> Iterator[Row]:
    key = ("inline",) + job.key()
    engine: Engine = _kept(key, job.make, lambda e: e.close())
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


def _processes(groups: list[Group], settings: Settings, job: Job, workers: int) -> Iterator[Row]:
    import concurrent.futures as cf
    import multiprocessing as mp
    # spawn: no fork of a process that may hold threads (tqdm's monitor, a Dask client).
    key = ("pool", workers) + job.key()
    ex: cf.ProcessPoolExecutor = _kept(key, lambda: cf.ProcessPoolExecutor(
        max_workers=workers, mp_context=mp.get_context("spawn"), initializer=_local_init,
        initargs=(job.engine, job.fmus_dir, job.controller, job.binary, job.digest, job.fmi)),
        lambda ex: ex.shutdown(wait=True, cancel_futures=True))
    ok = False
    pending: dict[cf.Future[Row], tuple[Optional[Point], Optional[list[tuple[Point, Params]]]]] = {
        ex.submit(local_solve, rep, rep_params, settings): (None, pts) for (rep, rep_params), pts in groups}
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
                    for p, params in pts or ():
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


def _dask(groups: list[Group], settings: Settings, job: Job, scheduler: Any) -> Iterator[Row]:
    distributed = extras.need("distributed", "dask", "a sweep on a Dask cluster")
    Client, as_completed = distributed.Client, distributed.as_completed
    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        fmus, binary = _send(client, job)
        futures: list[Any] = []
        points: dict[Any, Point] = {}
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
_SENT: dict[tuple[Any, ...], tuple[Any, Any]] = {}


def package_zip(folder: str) -> str:
    """This package as a zip in `folder`, with the study's rules inside (study_rules.json, read by
    vdcs_crash.rules): what a Dask worker imports, with no repository and no study binary."""
    import zipfile
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # .../vdcs_crash
    path = os.path.join(folder, "vdcs_crash.zip")
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for d, dirs, files in os.walk(root):
            dirs[:] = sorted(x for x in dirs if x != "__pycache__")
            for f in sorted(files):
                if f.endswith((".py", ".typed")):
                    full = os.path.join(d, f)
                    z.write(full, os.path.join("vdcs_crash", os.path.relpath(full, root)))
        z.writestr("vdcs_crash/" + study_rules.FILE_NAME, study_rules.text())
    return path


def _send(client: Any, job: Job) -> tuple[Any, Any]:
    """The workers import this package from its uploaded zip, not from a repository or an install;
    they get the FMUs and the engine's binary as scattered bytes (unpacked once per worker process,
    by digest). The zip goes to the workers only (a worker plugin: later workers get it too), not to
    the scheduler, which may be this very process (a LocalCluster)."""
    binary = engine_bundle(job.engine, job.binary)
    key = (client.id, job.digest, binary["digest"] if binary else None)
    if key not in _SENT:
        if not any(k[0] == client.id for k in _SENT):
            from distributed.diagnostics.plugin import UploadFile
            with tempfile.TemporaryDirectory() as folder:
                client.register_plugin(UploadFile(package_zip(folder)), name="vdcs_crash-package")
        fmus = client.scatter(job.fmus, broadcast=True)
        _SENT[key] = (fmus, client.scatter(binary, broadcast=True) if binary is not None else None)
    return _SENT[key]


def _failed(point: Point, settings: Settings, e: BaseException) -> Row:
    row = dict(normalise(point))
    row[KEY] = point_key(point, settings)
    row[ERROR] = _error(e)
    return row


def prepare(points: Sequence[Mapping[str, Any]], job: Job,
            settings: Settings) -> tuple[list[Point], list[Params], list[str]]:
    """The points normalised, each with its FMU parameters (checked against the FMUs'
    modelDescription before anything runs), and their keys."""
    normal = [normalise(p) for p in points]
    study = Described(job.fmus_dir)
    try:
        for p in normal:
            check_point(study, p)
        params = [overrides(study, p) for p in normal]
    finally:
        study.close()
    keys = [point_key(p, settings) for p in normal]
    if len(set(keys)) != len(keys):
        raise ValueError("the sweep holds the same point twice")
    return normal, params, keys


def _where(scheduler: Any, workers: Optional[int]) -> str:
    if scheduler is not None:
        return "Dask cluster %s" % getattr(getattr(scheduler, "scheduler", None), "address", scheduler)
    n = workers or default_workers()
    return "%d local process%s" % (n, "" if n == 1 else "es")


def _rows(groups: list[Group], settings: Settings, job: Job, workers: Optional[int],
          scheduler: Any) -> Iterator[Row]:
    if scheduler is not None:
        return _dask(groups, settings, job, scheduler)
    if (workers or default_workers()) == 1:
        return _inline(groups, settings, job)
    n = min(workers or default_workers(), sum(len(pts) for _, pts in groups))
    return _processes(groups, settings, job, n)


def run_sweep(points: Sequence[Mapping[str, Any]], fmus_dir: str, out: str, workers: Optional[int] = None,
              scheduler: Any = None,
              settings: Optional[Settings] = None, retry_failed: bool = False, progress: bool = True,
              log: Optional[Callable[[str], None]] = None, engine: str = DEFAULT_ENGINE,
              controller: Optional[Controller] = None, binary: Optional[str] = None, fmi: int = 2) -> list[Row]:
    """Run every point not yet in `out` and return the table (one typed dict per point, in the
    points' order). workers: local processes (default: every core; 1 = in this process);
    scheduler: a Dask scheduler address or distributed.Client (then `workers` is ignored);
    engine: "rust" (the study binary's batch mode, `binary`, default target/release/study) or
    "fmpy"; controller: a Controller (a user's FMU in place of one of ours); fmi: the FMI
    version of our FMUs in `fmus_dir`, 2 or 3 (FMUs of the other version are refused)."""
    log = log or (lambda s: print(s, file=sys.stderr))
    settings = settings or run_settings()
    fmi = fs.fmi_version(fmi)
    check_table_path(out)  # before any work: not a file of the user's, not a device
    check_parquet_path(out)
    fs.remove_stale_unpacked()  # what killed sweeps left in the temp dir
    fs.check_fmi(fs.study_fmus(fmus_dir), fmi)
    check_settings(settings, fmus_dir)
    job = Job(fmus_dir, engine, controller, binary, fmi)
    if (engine == "rust" and scheduler is None and controller is not None and controller.is_pythonfmu()
            and "libpython" not in os.environ.get("LD_PRELOAD", "")):
        raise ValueError("%s is a pythonfmu FMU: the Rust engine loads it only with the interpreter's "
                         "library preloaded, LD_PRELOAD=$(python3 -c 'import sysconfig, os; print(os.path.join("
                         "sysconfig.get_config_var(\"LIBDIR\"), sysconfig.get_config_var(\"INSTSONAME\")))') "
                         "(docs/sweeps.md), or use --engine fmpy" % controller.fmu)
    if engine == "rust" and not os.path.isfile(job.binary or ""):  # an error before anything runs
        raise ValueError("Rust engine %s not found: build it with `cargo build --release` (or use "
                         "--engine fmpy)" % job.binary)
    normal, params, keys = prepare(points, job, settings)
    table = Table(out, columns(normal))
    # A row counts only if it was computed with these very FMU files: after a rebuild with other
    # physics the points run again (and their new rows replace the old ones).
    done = {r[KEY] for r in table.rows if r.get("fmus") == job.digest and (not retry_failed or not r.get(ERROR))}
    stale = len({r[KEY] for r in table.rows if r.get("fmus") != job.digest} & set(keys))
    if stale:
        log("sweep: %d rows of %s were computed with other FMUs; those points run again" % (stale, out))
    by_solve: dict[str, Group] = {}
    for p, ps, k in zip(normal, params, keys):
        if k not in done:
            by_solve.setdefault(solve_key(p, ps, settings), ((p, ps), []))[1].append((p, ps))
    groups = list(by_solve.values())
    todo = sum(len(pts) for _, pts in groups)
    log("sweep: %d points, %d already in %s, %d to run (%d initial-speed solves) on %s, %s engine, FMI %d.0"
        % (len(normal), len(normal) - todo, out, todo, len(groups), _where(scheduler, workers), engine, fmi))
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


