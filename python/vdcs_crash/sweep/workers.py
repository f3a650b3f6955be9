"""What a worker process keeps: its engines, by the digests of the FMUs and the binary it was sent."""

from __future__ import annotations

import atexit
import hashlib
import os
import shutil
import tempfile
from typing import Any, Optional

from .. import fmpy_master as fs
from .engines import Controller, Engine, Params, Settings, engine_bin, evaluate, make_engine, solve_point
from .points import Point

# ---- what a worker gets: the FMUs and the engine, as bytes named by their digest ----
FMU_NAMES = (fs.PLANT_FMU, fs.ABS_FMU, fs.SUSPENSION_FMU)
CONTROLLER_FMU, MAPPING_FILE = "controller.fmu", "controller.map"


def _read(path: str) -> bytes:
    with open(path, "rb") as f:
        return f.read()


def bundle(fmus_dir: str, controller: Optional[Controller] = None, fmi: int = 2) -> dict[str, Any]:
    """The three .fmu files (and a user's controller FMU with its mapping) as bytes, with a
    digest naming them: what a remote worker gets, and what the table's `fmus` column says; and
    their FMI version `fmi` (the files differ between the versions, so the digest does too)."""
    blobs = {name: _read(os.path.join(fmus_dir, name)) for name in FMU_NAMES}
    replaces = None
    if controller is not None:
        blobs[CONTROLLER_FMU] = _read(controller.fmu)
        if controller.mapping:
            blobs[MAPPING_FILE] = _read(controller.mapping)
        replaces = controller.replaces
    return {"digest": fmus_digest(blobs, replaces), "files": blobs, "replaces": replaces, "fmi": fmi}


def fmus_digest(blobs: dict[str, bytes], replaces: Optional[str] = None) -> str:
    """16 hex digits of SHA-256 over the files' names and contents (and what a controller replaces)."""
    h = hashlib.sha256()
    for name in sorted(blobs):
        h.update(name.encode() + b"\0" + hashlib.sha256(blobs[name]).digest())
    if replaces:
        h.update(b"replaces\0" + replaces.encode())
    return h.hexdigest()[:16]


def engine_bundle(engine: str, binary: Optional[str] = None) -> Optional[dict[str, Any]]:
    """The Rust engine's binary as bytes with its digest (None for fmpy: the workers have it)."""
    if engine != "rust":
        return None
    path = engine_bin(binary)
    if not os.path.isfile(path):
        raise ValueError("Rust engine %s not found: build it with `cargo build --release` (or use "
                         "--engine fmpy)" % path)
    data = _read(path)
    return {"digest": hashlib.sha256(data).hexdigest()[:16], "data": data}


class _Cache:
    """This process's engines by the digests of their FMUs and binary: the FMUs are unpacked,
    and an engine process started, once per worker process, not once per point. Lives in the
    worker process only (a task's state is its arguments)."""

    def __init__(self) -> None:
        self.engines: dict[tuple[str, str, Optional[str]], Engine] = {}
        self.dirs: list[str] = []
        atexit.register(self.close)

    def _folder(self, digest: str, files: dict[str, bytes]) -> str:
        d = tempfile.mkdtemp(prefix="vdcs_sweep_%s_" % digest)
        self.dirs.append(d)
        for name, data in files.items():
            with open(os.path.join(d, name), "wb") as f:
                f.write(data)
        return d

    def get(self, engine: str, fmus: dict[str, Any], binary: Optional[dict[str, Any]] = None) -> Engine:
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
            e = self.engines[key] = make_engine(engine, d, controller, path, fmus.get("fmi", 2))
        return e

    def close(self) -> None:
        for e in self.engines.values():
            e.close()
        for d in self.dirs:
            shutil.rmtree(d, ignore_errors=True)
        self.engines, self.dirs = {}, []


_CACHE = _Cache()


def remote_solve(point: Point, params: Params, settings: Settings, engine: str, fmus: dict[str, Any],
                 binary: Optional[dict[str, Any]]) -> dict[str, Any]:
    """A Dask task: `fmus` and `binary` are the scattered bundles."""
    return solve_point(_CACHE.get(engine, fmus, binary), point, params, settings)


def remote_point(point: Point, params: Params, settings: Settings, engine: str, fmus: dict[str, Any],
                 binary: Optional[dict[str, Any]], solution: Optional[dict[str, Any]] = None) -> dict[str, Any]:
    """A Dask task: `fmus`, `binary` the scattered bundles, `solution` the result of remote_solve."""
    row = evaluate(_CACHE.get(engine, fmus, binary), point, params, settings, solution)
    row["fmus"] = fmus["digest"]
    return row


# The engine of a local pool's worker process, and the digest of its FMUs (set by _local_init).
_LOCAL: dict[str, Any] = {}


def _local_init(engine: str, fmus_dir: str, controller: Optional[Controller], binary: Optional[str],
                digest: str, fmi: int = 2) -> None:
    _LOCAL["engine"] = make_engine(engine, fmus_dir, controller, binary, fmi)
    _LOCAL["digest"] = digest
    atexit.register(_LOCAL["engine"].close)


def local_solve(point: Point, params: Params, settings: Settings) -> dict[str, Any]:
    return solve_point(_LOCAL["engine"], point, params, settings)


def local_point(point: Point, params: Params, settings: Settings,
                solution: Optional[dict[str, Any]] = None) -> dict[str, Any]:
    row = evaluate(_LOCAL["engine"], point, params, settings, solution)
    row["fmus"] = _LOCAL["digest"]
    return row


