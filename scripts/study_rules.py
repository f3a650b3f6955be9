"""The study's rules as the Rust study defines them, for the Python scripts.

The communication step, the impact and rest rules, the initial-speed
solver's settings, the names of the components, parameters and signals, the
cases and the columns of study.csv and runs.csv are not restated in Python:
they come from ``study --describe-json`` (crates/vdcs-tools/src/study/describe.rs), which
prints them from the constants the Rust study runs with. The binary is asked
once per process:

1. ``study_rules.json`` beside this file, if there is one: what a Dask
   worker has, where this module and that file are uploaded by
   scripts/vdcs_sweep.py and no repository or binary is present;
2. else the binary named by ``VDCS_STUDY_BIN``;
3. else target/release/study of this repository;
4. else ``cargo run --release --bin study`` (builds it).

docs/study.md says why a binary rather than a file written beside the
results.
"""

from __future__ import annotations

import functools
import json
import os
import subprocess
from typing import Any

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, ".."))
FILE_NAME = "study_rules.json"
# The layout of the description this module reads (crates/vdcs-tools/src/study/describe.rs FORMAT).
FORMAT = 1


def study_command() -> list[str]:
    """The command that runs the study binary, without arguments."""
    explicit = os.environ.get("VDCS_STUDY_BIN")
    if explicit:
        return [explicit]
    built = os.path.join(ROOT, "target", "release", "study")
    if os.path.isfile(built):
        return [built]
    manifest = os.path.join(ROOT, "Cargo.toml")
    return ["cargo", "run", "--release", "--quiet", "--manifest-path", manifest, "--bin", "study", "--"]


def _ask_binary() -> str:
    cmd = study_command() + ["--describe-json"]
    try:
        done = subprocess.run(cmd, check=True, capture_output=True, text=True)
    except (OSError, subprocess.CalledProcessError) as e:
        detail = getattr(e, "stderr", None) or str(e)
        raise RuntimeError("the study's rules: %s failed: %s" % (" ".join(cmd), detail.strip())) from e
    return done.stdout


@functools.lru_cache(maxsize=None)
def rules() -> dict[str, Any]:
    """The study's rules (the JSON of ``study --describe-json``), read once."""
    beside = os.path.join(HERE, FILE_NAME)
    if os.path.isfile(beside):
        with open(beside) as f:
            text = f.read()
    else:
        text = _ask_binary()
    data = json.loads(text)
    if data.get("format") != FORMAT:
        raise RuntimeError("the study's rules are of format %r, this script reads %r" % (data.get("format"), FORMAT))
    return data


def write(folder: str) -> str:
    """Write the rules as ``study_rules.json`` into `folder` (for uploading to workers); its path."""
    path = os.path.join(folder, FILE_NAME)
    with open(path, "w") as f:
        json.dump(rules(), f, indent=1)
    return path
