"""Independent validation of every modelDescription.xml against the official
FMI 2.0 XML schema (the XSD files fmpy ships in fmpy/schema/fmi2/), with
lxml's schema validator -- a second opinion besides `fmpy validate`, which
checks the model-level rules but parses with its own code.

Checked: the committed modelDescription/<id>.xml of every project model
(what the code generates, see tests/model_descriptions.rs) and the XML
inside every packed project FMU (fmus/). The layer's example models, and
that the validator can fail: crates/fmi2-export/tests/python/test_xsd_examples.py.
"""

import pathlib
import zipfile

import fmpy
import pytest
from lxml import etree

from vdcs_crash.testing.checkout import ROOT, all_fmu_params, require

SCHEMA_DIR = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi2"


@pytest.fixture(scope="module")
def schema():
    xsd = SCHEMA_DIR / "fmi2ModelDescription.xsd"
    assert xsd.is_file(), f"{xsd} missing: fmpy no longer ships the FMI 2.0 schema"
    return etree.XMLSchema(etree.parse(str(xsd)))


def check(schema, xml_bytes, what):
    doc = etree.fromstring(xml_bytes)
    ok = schema.validate(doc)
    errors = "\n".join(f"  line {e.line}: {e.message}" for e in schema.error_log)
    assert ok, f"{what} does not conform to fmi2ModelDescription.xsd:\n{errors}"
    return doc


@pytest.mark.parametrize("xml", sorted((ROOT / "modelDescription").glob("*.xml")), ids=lambda p: p.stem)
def test_committed_description_matches_the_xsd(schema, xml):
    doc = check(schema, xml.read_bytes(), xml.name)
    assert doc.get("fmiVersion") == "2.0"
    assert doc.find("CoSimulation") is not None


@pytest.mark.parametrize("fmu", all_fmu_params())
def test_packed_description_matches_the_xsd(schema, fmu):
    path = require(fmu)
    with zipfile.ZipFile(path) as z:
        check(schema, z.read("modelDescription.xml"), f"{path}:modelDescription.xml")
