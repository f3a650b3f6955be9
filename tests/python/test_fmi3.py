"""The project's FMI 3.0 FMUs in fmpy: the same models as the FMI 2.0 ones, packed
from the same library and the same tables (fmus/fmi3/). The layer's example
models as FMI 3.0 (and FMU3Slave on its conformance model):
crates/fmi2-export/tests/python/test_fmi3_examples.py.

Checked: `fmpy validate` finds no problem; every description conforms to the
standard's FMI 3.0 XSD (the files fmpy ships in fmpy/schema/fmi3/, copied from
the standard); fmpy.simulate_fmu runs each FMU and its results equal, bit
for bit, those of the FMI 2.0 FMU of the same model.
"""

from __future__ import annotations

import pathlib
import subprocess
import sys
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from lxml import etree

from vdcs_crash.testing.checkout import ROOT, all_fmu3_params, require

SCHEMA = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd"


@pytest.fixture(scope="module")
def schema() -> etree.XMLSchema:
    assert SCHEMA.is_file(), f"{SCHEMA} missing: fmpy no longer ships the FMI 3.0 schema"
    return etree.XMLSchema(etree.parse(str(SCHEMA)))


def check(schema: etree.XMLSchema, xml: bytes, what: str) -> etree._Element:
    """Validate against the XSD, failing with every error the validator lists."""
    doc = etree.fromstring(xml)
    ok = schema.validate(doc)
    errors = "\n".join(f"  line {e.line}: {e.message}" for e in schema.error_log)
    assert ok, f"{what} does not conform to fmi3ModelDescription.xsd:\n{errors}"
    return doc


def fmi2_twin(fmu3: str) -> str:
    """The FMI 2.0 FMU of the same model (one folder up)."""
    p = pathlib.Path(fmu3)
    return require(p.parent.parent / p.name)


# The project's FMI 3.0 goldens (the layer's examples': crates/fmi2-export/tests/python).
FMI3_GOLDENS = sorted((ROOT / "modelDescription" / "fmi3").glob("*.xml"))


@pytest.mark.parametrize("xml", FMI3_GOLDENS, ids=lambda p: p.stem)
def test_committed_fmi3_description_matches_the_xsd(schema: etree.XMLSchema, xml: pathlib.Path) -> None:
    doc = check(schema, xml.read_bytes(), xml.name)
    assert doc.get("fmiVersion") == "3.0"
    assert doc.get("instantiationToken") and doc.get("guid") is None
    cs = doc.find("CoSimulation")
    assert cs.get("canGetAndSetFMUState") == "true" and cs.get("canSerializeFMUState") == "true"
    assert cs.get("hasEventMode") == "false"
    independent = [v for v in doc.find("ModelVariables") if v.get("causality") == "independent"]
    assert [(v.tag, v.get("name")) for v in independent] == [("Float64", "time")]


@pytest.mark.parametrize("path", all_fmu3_params())
def test_packed_fmi3_fmu_validates(schema: etree.XMLSchema, path: pathlib.Path) -> None:
    fmu = require(path)
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        check(schema, z.read("modelDescription.xml"), f"{fmu}:modelDescription.xml")
    assert any(n.startswith("binaries/x86_64-linux/") and n.endswith(".so") for n in names), names
    assert validate_fmu(fmu) == []
    cli = pathlib.Path(sys.executable).with_name("fmpy")
    done = subprocess.run([str(cli), "validate", fmu], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.mark.parametrize("path", all_fmu3_params())
def test_simulate_fmu_gives_the_fmi2_results_bit_for_bit(path: pathlib.Path) -> None:
    """fmpy.simulate_fmu on the FMI 3.0 FMU and on its FMI 2.0 twin: the
    same default experiment, every common output column identical."""
    fmu3 = require(path)
    fmu2 = fmi2_twin(fmu3)
    md = read_model_description(fmu3)
    assert md.fmiVersion == "3.0"
    r3 = simulate_fmu(fmu3)
    r2 = simulate_fmu(fmu2)
    de = md.defaultExperiment
    assert r3["time"][-1] == pytest.approx(float(de.stopTime), rel=1e-9)
    common = [n for n in r2.dtype.names if n in r3.dtype.names]
    assert len(common) == len(r2.dtype.names), "an FMI 2.0 output is missing in FMI 3.0"
    for name in common:
        a, b = np.asarray(r2[name], dtype=float), np.asarray(r3[name], dtype=float)
        assert a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64)), name
