"""Where the FMUs under test are.

The export layer's example FMUs (the conformance model and Dahlquist) are
written by `cargo run --release --bin package -- --conformance target/conformance`
(scripts/test-all.sh does it); the project FMUs are fmus/<id>.fmu for every
modelDescription/<id>.xml. A missing example FMU is an error, a missing
project FMU is skipped with a message (an error with VDCS_REQUIRE_PROJECT_FMUS,
which scripts/test-all.sh sets in CI). Every skip is also written to the file
VDCS_SKIP_LOG names.
"""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONFORMANCE_ID = "Fmi2Conformance"
CONFORMANCE_FMU = pathlib.Path(
    os.environ.get("VDCS_CONFORMANCE_FMU", ROOT / "target" / "conformance" / f"{CONFORMANCE_ID}.fmu")
)

DAHLQUIST_ID = "Dahlquist"
DAHLQUIST_FMU = CONFORMANCE_FMU.with_name(f"{DAHLQUIST_ID}.fmu")


def project_ids():
    return sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml") if p.stem != CONFORMANCE_ID)


def all_fmu_params():
    params = [pytest.param(CONFORMANCE_FMU, id=CONFORMANCE_ID), pytest.param(DAHLQUIST_FMU, id=DAHLQUIST_ID)]
    params += [pytest.param(ROOT / "fmus" / f"{i}.fmu", id=i) for i in project_ids()]
    return params


def all_fmu3_params():
    """The same FMUs packed as FMI 3.0: the examples in target/conformance/fmi3/,
    the project's in fmus/fmi3/ (`cargo run --release --bin package` writes both)."""
    params = [pytest.param(CONFORMANCE_FMU.parent / "fmi3" / f"{i}.fmu", id=f"fmi3-{i}")
              for i in (CONFORMANCE_ID, DAHLQUIST_ID)]
    params += [pytest.param(ROOT / "fmus" / "fmi3" / f"{i}.fmu", id=f"fmi3-{i}") for i in project_ids()]
    return params


def require(path):
    """Fail for an example FMU of the export layer, skip for a project FMU not built yet."""
    path = pathlib.Path(path)
    if path.is_file():
        return str(path)
    if path in (CONFORMANCE_FMU, DAHLQUIST_FMU) or path.parent == CONFORMANCE_FMU.parent / "fmi3":
        pytest.fail(f"{path} missing: run scripts/test-all.sh "
                    "(or cargo run --release --bin package -- --conformance target/conformance)")
    reason = f"{path} not built (cargo build --release && cargo run --release --bin package)"
    if os.environ.get("VDCS_REQUIRE_PROJECT_FMUS"):
        pytest.fail(f"{reason}, and VDCS_REQUIRE_PROJECT_FMUS requires it")
    pytest.skip(reason)


def pytest_runtest_logreport(report):
    """Every skipped test, with its reason, into the file VDCS_SKIP_LOG names
    (scripts/test-all.sh prints them all at its end, and fails on any in CI)."""
    log = os.environ.get("VDCS_SKIP_LOG")
    if log and report.skipped:
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        with open(log, "a") as f:
            f.write(f"pytest: SKIP {report.nodeid}: {reason}\n")


@pytest.fixture
def conformance_fmu():
    return require(CONFORMANCE_FMU)


@pytest.fixture
def dahlquist_fmu():
    return require(DAHLQUIST_FMU)


# ---- the study's fixtures (test_fmpy_study.py, test_ssp.py, test_third_party.py) ----
# Its FMUs are packed into target/pytest-fmus (not fmus/) so these tests
# never run on a stale build; set VDCS_FMUS to use a folder of built FMUs.
# The Python code under test is the installed package vdcs_crash
# (`pip install -e python[test]`, scripts/test-all.sh); its command lines are
# the console scripts beside this interpreter.
import subprocess  # noqa: E402
import sys  # noqa: E402

BIN = pathlib.Path(sys.executable).parent
SWEEP = str(BIN / "vdcs-sweep")
OPTIMIZE = str(BIN / "vdcs-optimize")
FMPY_STUDY = str(BIN / "vdcs-fmpy-study")


def script(name):
    """The documentation tool scripts/NAME.py as a module (loaded from its file: the scripts
    are not a package and nothing is put on sys.path)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / (name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def cargo(*args):
    subprocess.run(["cargo", *args], cwd=str(ROOT), check=True)


@pytest.fixture(scope="session")
def fmus_dir():
    given = os.environ.get("VDCS_FMUS")
    if given:
        return given
    out = str(ROOT / "target" / "pytest-fmus")
    cargo("build", "--release", "--lib")
    cargo("run", "--release", "--quiet", "--bin", "package", "--", "--out", out)
    return out


@pytest.fixture(scope="session")
def study_bin():
    cargo("build", "--release", "--quiet", "--bin", "study")
    # where cargo put it: CARGO_TARGET_DIR when set, as for cargo itself
    return str(pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release" / "study")


@pytest.fixture(scope="session")
def engine_bin(study_bin):
    """The Rust engine of the sweeps: the study binary of this checkout, built now."""
    return study_bin


def run_master(study_bin, fmus_dir, out_dir, *args):
    """Run the Rust master; returns (study.csv rows, runs.csv rows) as dicts."""
    import csv
    subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out_dir), "--no-figures", *args], check=True)
    with open(os.path.join(str(out_dir), "study.csv")) as f:
        study = list(csv.DictReader(f))
    with open(os.path.join(str(out_dir), "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    return study, runs
