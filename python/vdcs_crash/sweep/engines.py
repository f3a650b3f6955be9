"""The engines that run a point: the Rust master (`study --batch`) or fmpy's FMU2Slave (FMU3Slave for
FMI 3.0 FMUs) in Python."""

from __future__ import annotations

import json
import os
import re
import socket
import subprocess
import time
from typing import IO, Any, Optional, Union

from .. import fmpy_master as fs
from .. import locate
from .points import CASE, SCENARIO, SPEED, WALL, Point, normalise, point_key
from .table import ERROR, KEY, RESULT_COLUMNS

# A point's parameter overrides (points.overrides) and its run settings (points.run_settings).
Params = list[tuple[str, float]]
Settings = dict[str, Any]


class Variant:
    """The study with a point's parameters added to every run it builds (the initial-speed
    solve's pre-impact runs too: friction or ABS changes move v0)."""

    def __init__(self, study: fs.Study, params: Params, wall_s: Optional[float] = None) -> None:
        self.study, self.params = study, params
        self.units, self.replacement = study.units, study.replacement
        self.built: list[_System] = []
        # the point's wall-time limit, checked at every communication point of its runs
        self.deadline: Optional[tuple[float, float]] = None if wall_s is None else (time.monotonic() + wall_s, wall_s)

    def components(self, case: str) -> list[tuple[str, fs.Unit]]:
        return self.study.components(case)

    def parameters(self, scenario: str, case: str, speed_kmh: float, v0: float,
                   d0: float) -> list[tuple[str, float]]:
        present = {n for n, _ in self.components(case)}
        extra = [(n, v) for n, v in self.params if n.split(".", 1)[0] in present]
        return self.study.parameters(scenario, case, speed_kmh, v0, d0) + extra

    def build(self, scenario: str, case: str, speed_kmh: float, v0: float, d0: float) -> _System:
        sys_ = _System(self, scenario, case, speed_kmh, v0, d0)
        self.built.append(sys_)
        return sys_

    def cleanup(self) -> None:
        """Free the instances of runs that stopped on an error (fmpy_master frees only the runs
        that end normally): a worker that sees many failing points must not pile them up."""
        for sys_ in self.built:
            sys_.free()
        self.built = []


class _System(fs.System):
    """A coupled run that checks its study's wall-time limit at every step and can be freed after
    an error."""

    def __init__(self, *args: Any) -> None:
        self.comps, self.freed = [], False
        self.deadline: Optional[tuple[float, float]] = getattr(args[0], "deadline", None)
        try:
            super().__init__(*args)
        except Exception:
            self.free()
            raise

    def step(self, t: float, h: float) -> None:
        if self.deadline is not None and time.monotonic() >= self.deadline[0]:
            raise TimeoutError("wall-time limit of %r s reached (at t = %r s of a co-simulation); the point "
                               "was stopped" % (self.deadline[1], t))
        super().step(t, h)

    def free(self) -> None:
        if self.freed:
            return
        self.freed = True
        for _, _, s in self.comps:
            for call in (s.terminate, s.freeInstance):
                try:
                    call()
                except Exception:  # an instance in the error state refuses terminate; free it anyway
                    pass
# ---- engines: what runs a point ----
# How much longer than the point's limit the sweep waits for the Rust engine's answer before it
# stops the engine (stuck inside one FMU step, where the engine cannot check its limit).
ENGINE_GRACE = 30.0

ENGINES = ("rust", "fmpy")
DEFAULT_ENGINE = "rust"


def engine_bin(binary: Optional[str] = None) -> str:
    """The study binary whose `--batch` mode is the Rust engine (crates/vdcs-tools/src/study/batch.rs):
    `binary`, else VDCS_STUDY_BIN, else the checkout's build (vdcs_crash.locate)."""
    return locate.study_bin(binary)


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

    def study_args(self) -> tuple[str, str, Optional[str]]:
        """fmpy_master.Study's arguments after the FMU folder."""
        return self.fmu, self.replaces, self.mapping


class FmpyEngine:
    """Points through fmpy's FMU2Slave (FMI 2.0) or FMU3Slave (FMI 3.0, `fmi` = 3) in this Python
    process (vdcs_crash.fmpy_master)."""

    name = "fmpy"

    def __init__(self, fmus_dir: str, controller: Optional[Controller] = None, fmi: int = 2) -> None:
        fmu, replaces, mapping = controller.study_args() if controller else (None, fs.ABS, None)
        self.study = fs.Study(fmus_dir, fmu, replaces, mapping, fmi=fmi)
        self.label = "fmpy"

    def solve(self, point: Point, params: Params, settings: Settings) -> dict[str, Any]:
        variant = Variant(self.study, params, settings.get(WALL))
        try:
            v0, d0, n = fs.solve_case(variant, point[SCENARIO], point[CASE], point[SPEED], settings["step"],
                                      settings["zero_first"])
        finally:
            variant.cleanup()
        return {"v0": v0, "d0": d0, "solver_evaluations": n}

    def run(self, point: Point, params: Params, settings: Settings, given: dict[str, float]) -> dict[str, Any]:
        variant = Variant(self.study, params, settings.get(WALL))
        try:
            return fs.run(variant, point[SCENARIO], point[CASE], point[SPEED], h=settings["step"],
                          t_end=settings["t_end"], t_max=settings["t_max"], zero_first=settings["zero_first"],
                          **given)
        finally:
            variant.cleanup()

    def cpu_seconds(self) -> float:
        return 0.0  # the runs are this process's own CPU time

    def close(self) -> None:
        self.study.close()


def _proc_cpu(pid: int) -> float:
    """CPU seconds (user + system) of a child process so far, from /proc; 0 where there is none."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return 0.0


def _token(name: str, value: float) -> str:
    """`name=value` of a request line (the value as Python's repr of the float)."""
    if re.search(r"[\s=]", name):
        raise ValueError("parameter name %r: no spaces or '=' in the Rust engine's requests" % name)
    return "%s=%r" % (name, float(value))


class RustEngine:
    """Points through the project's Rust master: one `study --batch` process, started once and
    fed one point per request line (crates/vdcs-tools/src/study/batch.rs); it loads (unpacks) the FMUs once.
    A process that dies (a crashing FMU) fails its point and is started again for the next."""

    name = "rust"

    def __init__(self, binary: str, fmus_dir: str, controller: Optional[Controller] = None, fmi: int = 2) -> None:
        if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
            raise ValueError("Rust engine %s not found: build it with `cargo build --release` (or use "
                             "--engine fmpy)" % binary)
        # --fmi: the engine runs our FMUs through that version's calls and refuses the other's
        self.cmd = [binary, "--batch", "--fmus", fmus_dir, "--fmi", str(fmi)]
        if controller is not None:
            self.cmd += ["--controller-fmu", controller.fmu, "--replaces", controller.replaces]
            if controller.mapping:
                self.cmd += ["--mapping", controller.mapping]
        self.proc: Optional[subprocess.Popen[str]] = None
        self.pid: int  # set by _start, which raises when the engine does not start
        self._start()

    @property
    def label(self) -> str:
        return "rust:%d" % self.pid

    def _start(self) -> None:
        # stderr stays the worker's: the FMUs' log messages (why a value was refused) go there.
        self.proc = subprocess.Popen(self.cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                                     bufsize=1)
        ready = self._read()
        if not ready.get("ready"):
            raise EngineError("the Rust engine did not start: %s" % ready.get("error", ready))
        self.pid = ready["pid"]

    def _running(self) -> tuple[subprocess.Popen[str], IO[str], IO[str]]:
        """The engine process with its pipes (stdin, stdout), which _start made."""
        proc = self.proc
        if proc is None or proc.stdin is None or proc.stdout is None:
            raise EngineError("the Rust engine (%s) is not running" % " ".join(self.cmd))
        return proc, proc.stdin, proc.stdout

    def _read(self, timeout: Optional[float] = None) -> dict[str, Any]:
        proc, _, stdout = self._running()
        if timeout is not None:
            import select
            ready, _, _ = select.select([stdout], [], [], timeout)
            if not ready:  # the engine is stuck inside a step: stop it, the next point starts another
                proc.kill()
                proc.wait()
                self.proc = None
                raise EngineError("no answer within %r s (the point's wall-time limit and %r s): the "
                                  "engine was stopped" % (timeout, ENGINE_GRACE))
        line = stdout.readline()
        if not line:
            status = proc.wait()
            self.proc = None
            raise EngineError("the Rust engine (%s) ended with status %s" % (" ".join(self.cmd), status))
        answer: dict[str, Any] = json.loads(line)
        return answer

    def request(self, line: str, timeout: Optional[float] = None) -> dict[str, Any]:
        if self.proc is None:
            self._start()
        _, stdin, _ = self._running()
        try:
            stdin.write(line + "\n")
            stdin.flush()
        except OSError:
            pass  # it died; _read says how
        answer = self._read(timeout)
        if not answer.get("ok"):
            raise EngineError(answer.get("error", "no answer"))
        return answer

    @staticmethod
    def _head(op: str, point: Point, params: Params, settings: Settings) -> list[str]:
        words = [op, "scenario=" + point[SCENARIO], "case=" + point[CASE], _token("speed_kmh", point[SPEED]),
                 _token("step", settings["step"]), "zero_first=%d" % bool(settings["zero_first"])]
        if settings.get(WALL) is not None:
            words.append(_token(WALL, settings[WALL]))
        return words + [_token(n, v) for n, v in params]

    @staticmethod
    def _timeout(settings: Settings) -> Optional[float]:
        w: Optional[float] = settings.get(WALL)
        return None if w is None else w + ENGINE_GRACE

    def solve(self, point: Point, params: Params, settings: Settings) -> dict[str, Any]:
        a = self.request(" ".join(self._head("solve", point, params, settings)), self._timeout(settings))
        return {"v0": a["v0"], "d0": a["d0"], "solver_evaluations": a["solver_evaluations"]}

    def run(self, point: Point, params: Params, settings: Settings, given: dict[str, float]) -> dict[str, Any]:
        words = self._head("run", point, params, settings)
        if settings["t_end"] is not None:
            words.append(_token("t_end", settings["t_end"]))
        else:
            words.append(_token("t_max", settings["t_max"]))
        if given:
            words += [_token("v0", given["v0"]), _token("d0", given["d0"])]
        a = self.request(" ".join(words), self._timeout(settings))
        return {c: a[c] for c in RESULT_COLUMNS}

    def cpu_seconds(self) -> float:
        return _proc_cpu(self.pid) if self.proc is not None else 0.0

    def close(self) -> None:
        if self.proc is not None:
            proc, stdin, stdout = self._running()
            stdin.close()
            proc.wait()
            stdout.close()
            self.proc = None


# What runs a point: either engine (they answer the same calls).
Engine = Union[FmpyEngine, RustEngine]


def make_engine(engine: str, fmus_dir: str, controller: Optional[Controller] = None,
                binary: Optional[str] = None, fmi: int = 2) -> Engine:
    """An engine on our FMUs of FMI version `fmi` in `fmus_dir` (and a user's controller)."""
    if engine == "rust":
        return RustEngine(engine_bin(binary), fmus_dir, controller, fmi)
    if engine == "fmpy":
        return FmpyEngine(fmus_dir, controller, fmi)
    raise ValueError("engine %r: one of %s" % (engine, ", ".join(ENGINES)))


def _error(e: BaseException) -> str:
    return "%s: %s" % (type(e).__name__, e)


def solve_point(engine: Engine, point: Point, params: Params, settings: Settings) -> dict[str, Any]:
    """The initial conditions of a point: {v0, d0, solver_evaluations, error, seconds}."""
    point = normalise(point)
    t0 = time.perf_counter()
    try:
        out = engine.solve(point, params, settings)
        out.update({ERROR: "", "seconds": time.perf_counter() - t0})
        return out
    except Exception as e:
        return {ERROR: _error(e)}


def evaluate(engine: Engine, point: Point, params: Params, settings: Settings,
             solution: Optional[dict[str, Any]] = None) -> dict[str, Any]:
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


