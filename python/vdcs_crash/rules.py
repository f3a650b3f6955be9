"""The study's rules as the Rust study defines them, for the Python side.

The communication step, the impact and rest rules, the initial-speed
solver's settings, the names of the components, parameters and signals, the
cases, the columns of study.csv and runs.csv, every FMU parameter (with when
it acts) and the sweeps' parameter families are not restated in Python: they
come from ``study --describe-json`` (crates/vdcs-tools/src/study/describe.rs),
which prints them from the constants the Rust study runs with. The binary is
asked once per process:

1. ``study_rules.json`` inside this package, if there is one: what a Dask
   worker has, where the package is uploaded (as a zip, with that file) by
   the sweeps and no repository or binary is present;
2. else the study binary that :func:`vdcs_crash.locate.study_bin` finds
   (``VDCS_STUDY_BIN``, the checkout's build, ``study`` on PATH);
3. else, inside a checkout, ``cargo run --release --bin study`` (builds it).

docs/study.md says why a binary rather than a file written beside the
results.
"""

from __future__ import annotations

import functools
import json
import os
import pkgutil
import subprocess
from typing import Any

from . import locate

FILE_NAME = "study_rules.json"
# The layout of the description this module reads (crates/vdcs-tools/src/study/describe.rs FORMAT).
FORMAT = 1


def study_command() -> list[str]:
    """The command that runs the study binary, without arguments."""
    try:
        return [locate.study_bin()]
    except locate.NotFound:
        root = locate.checkout()
        if root is None:
            raise
    manifest = os.path.join(root, "Cargo.toml")
    return ["cargo", "run", "--release", "--quiet", "--manifest-path", manifest, "--bin", "study", "--"]


def _ask_binary() -> str:
    cmd = study_command() + ["--describe-json"]
    try:
        done = subprocess.run(cmd, check=True, capture_output=True, text=True)
    except (OSError, subprocess.CalledProcessError) as e:
        detail = getattr(e, "stderr", None) or str(e)
        raise RuntimeError("the study's rules: %s failed: %s" % (" ".join(cmd), detail.strip())) from e
    return done.stdout


def _bundled() -> str | None:
    """The rules shipped inside the package (a Dask worker's upload), if any."""
    try:
        data = pkgutil.get_data(__package__ or "vdcs_crash", FILE_NAME)
    except OSError:
        return None
    return None if data is None else data.decode()


@functools.lru_cache(maxsize=None)
def rules() -> dict[str, Any]:
    """The study's rules (the JSON of ``study --describe-json``), read once."""
    text = _bundled()
    if text is None:
        text = _ask_binary()
    data: dict[str, Any] = json.loads(text)
    if data.get("format") != FORMAT:
        raise RuntimeError("the study's rules are of format %r, this package reads %r" % (data.get("format"), FORMAT))
    return data


def text() -> str:
    """The rules as JSON text (what a Dask worker gets inside the package's zip)."""
    return json.dumps(rules(), indent=1)


def after_contact() -> frozenset[str]:
    """The FMU parameters that act only after first contact, as "Fmu.name" (the model's own
    declaration, `Acts` in src/spec.rs): runs that differ only in them share their approach."""
    return frozenset("%s.%s" % (p["fmu"], p["name"]) for p in rules()["fmu_parameters"] if p["after_contact"])


def families() -> dict[str, dict[str, Any]]:
    """The sweeps' convenience knobs by name: {description, members, roles} (members "Fmu.name")."""
    fams: dict[str, dict[str, Any]] = rules()["families"]
    return fams
