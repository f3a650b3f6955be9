"""The repository the tests run in, and the helpers tests/python share (they import them from here,
never from conftest.py: a test module imported as `conftest` is another copy of the real conftest,
and importing it depends on the tests' folder being on sys.path).

The package must be this checkout's editable install (`pip install -e python[test]`,
scripts/test-all.sh makes sure of it): `ROOT` is the checkout holding it. tests/python/conftest.py
keeps the pytest hooks and fixtures, built on these functions.

Where the FMUs under test are: the project FMUs are fmus/<id>.fmu (fmus/fmi3/<id>.fmu as FMI 3.0)
for every modelDescription/<id>.xml. A missing project FMU is skipped with a message (an error with
VDCS_REQUIRE_PROJECT_FMUS, which scripts/test-all.sh sets in CI). The export layer's example FMUs
(the conformance model and Dahlquist) have tests of their own, crates/fmi2-export/tests/python,
which pack them themselves.
"""

from __future__ import annotations

import csv
import importlib.util
import os
import pathlib
import subprocess
import sys
import types
from typing import Any

import pytest

from vdcs_crash import locate


def _root() -> pathlib.Path:
    """The checkout of this (editable) package; an installed wheel has none to test."""
    root = locate.checkout()
    if root is None:
        raise RuntimeError("vdcs_crash is not installed from a checkout: the tests need "
                           "`pip install -e python[test]` in the repository")
    return pathlib.Path(root).resolve()


ROOT = _root()

# The Python code under test is the installed package; its command lines are the console scripts
# beside this interpreter.
BIN = pathlib.Path(sys.executable).parent
SWEEP = str(BIN / "vdcs-sweep")
OPTIMIZE = str(BIN / "vdcs-optimize")
FMPY_STUDY = str(BIN / "vdcs-fmpy-study")


def project_ids() -> list[str]:
    """The project FMUs' ids: every modelDescription/<id>.xml."""
    return sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))


def all_fmu_params() -> list[Any]:
    """Every project FMU as a pytest parameter named by its id."""
    return [pytest.param(ROOT / "fmus" / f"{i}.fmu", id=i) for i in project_ids()]


def all_fmu3_params() -> list[Any]:
    """The same FMUs packed as FMI 3.0, in fmus/fmi3/ (`cargo run --release --bin package`
    writes both)."""
    return [pytest.param(ROOT / "fmus" / "fmi3" / f"{i}.fmu", id=f"fmi3-{i}") for i in project_ids()]


def require(path: str | os.PathLike[str]) -> str:
    """The path of a project FMU, skipped (with the reason) when it is not built yet."""
    path = pathlib.Path(path)
    if path.is_file():
        return str(path)
    reason = f"{path} not built (cargo build --release && cargo run --release --bin package)"
    if os.environ.get("VDCS_REQUIRE_PROJECT_FMUS"):
        pytest.fail(f"{reason}, and VDCS_REQUIRE_PROJECT_FMUS requires it")
    pytest.skip(reason)


def script(name: str) -> types.ModuleType:
    """The documentation tool scripts/NAME.py as a module (loaded from its file: the scripts
    are not a package and nothing is put on sys.path)."""
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / (name + ".py"))
    if spec is None or spec.loader is None:
        raise ImportError(f"scripts/{name}.py cannot be loaded")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def cargo(*args: str) -> None:
    """Run cargo in the checkout (its CARGO_TARGET_DIR, when set, as for cargo itself)."""
    subprocess.run(["cargo", *args], cwd=str(ROOT), check=True)


def study_bin_path() -> str:
    """Where `cargo build --release --bin study` puts the binary: CARGO_TARGET_DIR when set."""
    return str(pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release" / "study")


def run_master(study_bin: str, fmus_dir: str, out_dir: str | os.PathLike[str],
               *args: str) -> tuple[list[dict[str, str]], list[dict[str, str]]]:
    """Run the Rust master; returns (study.csv rows, runs.csv rows) as dicts."""
    subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out_dir), "--no-figures", *args], check=True)
    with open(os.path.join(str(out_dir), "study.csv")) as f:
        study = list(csv.DictReader(f))
    with open(os.path.join(str(out_dir), "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    return study, runs
