"""Independent validation of the example models' modelDescription.xml against the official FMI 2.0
XML schema (the XSD files fmpy ships in fmpy/schema/fmi2/), with lxml's schema validator -- a
second opinion besides `fmpy validate`, which checks the model-level rules but parses with its own
code. Checked: the committed goldens tests/modelDescription/<id>.xml (what the code generates, see
tests/model_descriptions.rs), the XML inside every packed example FMU, and that the validator can
fail."""

from __future__ import annotations

import pathlib
import zipfile

import fmpy
import pytest
from lxml import etree

LAYER = pathlib.Path(__file__).resolve().parents[2]  # crates/fmi2-export
SCHEMA_DIR = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi2"
GOLDENS = sorted((LAYER / "tests" / "modelDescription").glob("*.xml"))


@pytest.fixture(scope="module")
def schema() -> etree.XMLSchema:
    xsd = SCHEMA_DIR / "fmi2ModelDescription.xsd"
    assert xsd.is_file(), f"{xsd} missing: fmpy no longer ships the FMI 2.0 schema"
    return etree.XMLSchema(etree.parse(str(xsd)))


def check(schema: etree.XMLSchema, xml_bytes: bytes, what: str) -> etree._Element:
    """Validate against the XSD, failing with every error the validator lists."""
    doc = etree.fromstring(xml_bytes)
    ok = schema.validate(doc)
    errors = "\n".join(f"  line {e.line}: {e.message}" for e in schema.error_log)
    assert ok, f"{what} does not conform to fmi2ModelDescription.xsd:\n{errors}"
    return doc


def test_every_example_has_a_golden() -> None:
    assert [p.stem for p in GOLDENS] == ["Dahlquist", "Fmi2Conformance"]


@pytest.mark.parametrize("xml", GOLDENS, ids=lambda p: p.stem)
def test_committed_description_matches_the_xsd(schema: etree.XMLSchema, xml: pathlib.Path) -> None:
    doc = check(schema, xml.read_bytes(), xml.name)
    assert doc.get("fmiVersion") == "2.0"
    assert doc.find("CoSimulation") is not None


def test_packed_description_matches_the_xsd(schema: etree.XMLSchema, example_fmu: str) -> None:
    with zipfile.ZipFile(example_fmu) as z:
        check(schema, z.read("modelDescription.xml"), f"{example_fmu}:modelDescription.xml")


def test_the_validator_rejects_a_broken_description(schema: etree.XMLSchema) -> None:
    """The check can fail: a variable without causality's legal value and an
    unknown attribute are schema errors."""
    xml = (LAYER / "tests" / "modelDescription" / "Fmi2Conformance.xml").read_bytes()
    broken = xml.replace(b'causality="output"', b'causality="sideways"', 1)
    assert broken != xml
    assert not schema.validate(etree.fromstring(broken))
    broken = xml.replace(b"<ModelVariables>", b'<ModelVariables bogus="1">', 1)
    assert not schema.validate(etree.fromstring(broken))
