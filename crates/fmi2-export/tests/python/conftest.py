"""The fixtures of the FMI layer's Python tests: its example FMUs (the conformance model and
Dahlquist, FMI 2.0 and FMI 3.0), packed once per session by the layer's own packer,
`cargo run --release -p fmi2-export-testing --bin pack-examples -- DIR` (run from the layer's
folder), or taken from the folder FMI2_EXPORT_FMUS names (<id>.fmu and fmi3/<id>.fmu).
Nothing here needs the project the layer lives in: fmpy, numpy, lxml and pytest only.
"""

from __future__ import annotations

import os
import pathlib
import subprocess

import pytest

LAYER = pathlib.Path(__file__).resolve().parents[2]
"""The layer's folder, crates/fmi2-export."""

CONFORMANCE_ID = "Fmi2Conformance"
DAHLQUIST_ID = "Dahlquist"
EXAMPLE_IDS = (CONFORMANCE_ID, DAHLQUIST_ID)


@pytest.fixture(scope="session")
def examples_dir(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """The folder of the packed example FMUs (FMI 3.0 ones in its fmi3/)."""
    given = os.environ.get("FMI2_EXPORT_FMUS")
    if given:
        return pathlib.Path(given)
    out = tmp_path_factory.mktemp("example-fmus")
    subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "fmi2-export-testing",
                    "--bin", "pack-examples", "--", str(out)], cwd=str(LAYER), check=True,
                   stdout=subprocess.DEVNULL)
    return out


def example(examples_dir: pathlib.Path, ident: str, fmi3: bool = False) -> str:
    """The packed example `ident`, failing (never skipping) when it is missing."""
    path = examples_dir / "fmi3" / f"{ident}.fmu" if fmi3 else examples_dir / f"{ident}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} missing: FMI2_EXPORT_FMUS must name a folder written by pack-examples")
    return str(path)


@pytest.fixture
def conformance_fmu(examples_dir: pathlib.Path) -> str:
    return example(examples_dir, CONFORMANCE_ID)


@pytest.fixture
def dahlquist_fmu(examples_dir: pathlib.Path) -> str:
    return example(examples_dir, DAHLQUIST_ID)


@pytest.fixture
def conformance3_fmu(examples_dir: pathlib.Path) -> str:
    return example(examples_dir, CONFORMANCE_ID, fmi3=True)


@pytest.fixture(params=EXAMPLE_IDS)
def example_fmu(request: pytest.FixtureRequest, examples_dir: pathlib.Path) -> str:
    """Every example FMU (FMI 2.0), one test each."""
    return example(examples_dir, request.param)


@pytest.fixture(params=EXAMPLE_IDS)
def example_fmu3(request: pytest.FixtureRequest, examples_dir: pathlib.Path) -> tuple[str, str]:
    """Every example FMU as FMI 3.0, with its FMI 2.0 twin: (fmi3, fmi2)."""
    return example(examples_dir, request.param, fmi3=True), example(examples_dir, request.param)
