"""Where the FMUs and the study binary (the Rust engine) are.

The package works outside the repository: the folder of the three .fmu files
and the ``study`` binary are found, in this order, from

1. an explicit argument (``--fmus``, ``--engine-bin`` on the command lines);
2. an environment variable: ``VDCS_FMUS`` (the FMU folder), ``VDCS_STUDY_BIN``
   (the binary);
3. the checkout the package sits in, when it was installed from one
   (``pip install -e python``): its ``fmus/`` and ``target/release/study``
   (``$CARGO_TARGET_DIR/release/study`` when that is set);
4. for the binary only: ``study`` on ``PATH``.

The FMI 3.0 FMUs (``--fmi 3``) are where ``package`` writes them, in the
``fmi3/`` subfolder of the FMI 2.0 folder: of ``VDCS_FMUS`` or of the
checkout's ``fmus/``, as the study binary's ``--fmi 3`` reads ``fmus/fmi3``.
An explicit folder is taken as it is, for either version.

When none holds, :class:`NotFound` says in one line what to give. Nothing
here looks at the current directory: a sweep run from any folder finds the
same files.
"""

from __future__ import annotations

import os
import shutil

FMUS_ENV = "VDCS_FMUS"
STUDY_BIN_ENV = "VDCS_STUDY_BIN"
# The subfolder of the FMI 2.0 folder that `package` writes the FMI 3.0 FMUs into.
FMI3_SUBDIR = "fmi3"


class NotFound(ValueError):
    """The FMUs or the study binary could not be located; the message says how to name them."""


def checkout() -> str | None:
    """The repository this package was installed from (editable), if it is one: the folder
    two levels up holding Cargo.toml and modelDescription/; None for an installed wheel."""
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    if os.path.isfile(os.path.join(root, "Cargo.toml")) and os.path.isdir(os.path.join(root, "modelDescription")):
        return root
    return None


def fmus_dir(explicit: str | None = None, fmi: int = 2) -> str:
    """The folder of the three .fmu files of FMI version `fmi` (see the module docs for the order)."""
    if explicit:
        return explicit
    sub = (FMI3_SUBDIR,) if fmi == 3 else ()
    env = os.environ.get(FMUS_ENV)
    if env:
        return os.path.join(env, *sub)
    root = checkout()
    if root is not None:
        return os.path.join(root, "fmus", *sub)
    raise NotFound("no FMU folder: give --fmus DIR (or set %s=DIR) with CrashPlant.fmu, AbsController.fmu "
                   "and ActiveSuspension.fmu (`cargo run --release --bin package` packs them into fmus/)"
                   % FMUS_ENV)


def study_bin_candidates() -> list[str]:
    """The study binaries tried after an explicit one, best first (none need exist)."""
    out = []
    env = os.environ.get(STUDY_BIN_ENV)
    if env:
        return [env]
    root = checkout()
    if root is not None:
        target = os.environ.get("CARGO_TARGET_DIR") or os.path.join(root, "target")
        out.append(os.path.join(target, "release", "study"))
    on_path = shutil.which("study")
    if on_path:
        out.append(on_path)
    return out


def study_bin(explicit: str | None = None) -> str:
    """The study binary (the Rust engine; the source of the study's rules): the explicit path,
    else the first existing candidate of `study_bin_candidates`."""
    if explicit:
        return explicit
    for path in study_bin_candidates():
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
    raise NotFound("no study binary: give --engine-bin PATH (or set %s=PATH); build it with "
                   "`cargo build --release --bin study` in the repository (or use --engine fmpy)" % STUDY_BIN_ENV)


def require_file(path: str, what: str) -> str:
    """`path` if it is a file, else NotFound naming `what` and how to give it."""
    if not os.path.isfile(path):
        raise NotFound("%s %s: no such file" % (what, path))
    return path
