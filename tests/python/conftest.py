"""The pytest hooks and fixtures of tests/python. The helpers the tests share (where the checkout
and the FMUs are, `require`, `run_master`, the console scripts) are in the package,
vdcs_crash.testing.checkout: the tests import them from there, never from this file. Every skip is
also written to the file VDCS_SKIP_LOG names.

The study's FMUs are packed into target/pytest-fmus (not fmus/) so the tests using `fmus_dir`
never run on a stale build; set VDCS_FMUS to use a folder of built FMUs.
"""

from __future__ import annotations

import os
import pathlib

import pytest

from vdcs_crash.testing.checkout import ROOT, cargo, require, study_bin_path

if ROOT != pathlib.Path(__file__).resolve().parents[2]:
    raise RuntimeError(f"vdcs_crash is installed from {ROOT}, not from this checkout: run "
                       "`pip install -e python[test]` here (scripts/test-all.sh does it)")


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    """Every skipped test, with its reason, into the file VDCS_SKIP_LOG names
    (scripts/test-all.sh prints them all at its end, and fails on any in CI)."""
    log = os.environ.get("VDCS_SKIP_LOG")
    if log and report.skipped:
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        with open(log, "a") as f:
            f.write(f"pytest: SKIP {report.nodeid}: {reason}\n")


@pytest.fixture(scope="session")
def fmus_dir() -> str:
    given = os.environ.get("VDCS_FMUS")
    if given:
        return given
    out = str(ROOT / "target" / "pytest-fmus")
    cargo("build", "--release", "--lib")
    cargo("run", "--release", "--quiet", "--bin", "package", "--", "--out", out)
    return out


@pytest.fixture(scope="session")
def fmus3_dir(fmus_dir: str) -> str:
    """The same FMUs packed as FMI 3.0: `package` writes them into the fmi3/ subfolder."""
    folder = os.path.join(fmus_dir, "fmi3")
    for name in ("CrashPlant.fmu", "AbsController.fmu", "ActiveSuspension.fmu"):
        require(os.path.join(folder, name))
    return folder


@pytest.fixture(scope="session")
def study_bin() -> str:
    cargo("build", "--release", "--quiet", "--bin", "study")
    return study_bin_path()


@pytest.fixture(scope="session")
def engine_bin(study_bin: str) -> str:
    """The Rust engine of the sweeps: the study binary of this checkout, built now."""
    return study_bin
