"""Where the FMUs under test are.

The conformance FMU of the FMI layer is written by
`cargo run --release --bin package -- --conformance target/conformance`
(scripts/test-all.sh does it); the project FMUs are fmus/<id>.fmu for every
modelDescription/<id>.xml. A missing conformance FMU is an error, a missing
project FMU is skipped with a message.
"""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONFORMANCE_ID = "Fmi2Conformance"
CONFORMANCE_FMU = pathlib.Path(
    os.environ.get("VDCS_CONFORMANCE_FMU", ROOT / "target" / "conformance" / f"{CONFORMANCE_ID}.fmu")
)


def project_ids():
    return sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml") if p.stem != CONFORMANCE_ID)


def all_fmu_params():
    params = [pytest.param(CONFORMANCE_FMU, id=CONFORMANCE_ID)]
    params += [pytest.param(ROOT / "fmus" / f"{i}.fmu", id=i) for i in project_ids()]
    return params


def require(path):
    """Fail for the conformance FMU, skip for a project FMU not built yet."""
    path = pathlib.Path(path)
    if path.is_file():
        return str(path)
    if path == CONFORMANCE_FMU:
        pytest.fail(f"{path} missing: run scripts/test-all.sh "
                    "(or cargo run --release --bin package -- --conformance target/conformance)")
    pytest.skip(f"{path} not built (cargo build --release && cargo run --release --bin package)")


@pytest.fixture
def conformance_fmu():
    return require(CONFORMANCE_FMU)
