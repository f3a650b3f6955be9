"""The layer's example models as FMI 3.0 FMUs in fmpy: packed from the same library and the same
tables as their FMI 2.0 FMUs.

Checked: every committed FMI 3.0 golden of the examples (tests/modelDescription/fmi3) and every
packed description conforms to the standard's FMI 3.0 XSD (the files fmpy ships in
fmpy/schema/fmi3/, copied from the standard), and the validator can fail; `fmpy validate` finds
no problem; fmpy.simulate_fmu gives, bit for bit, the results of the FMI 2.0 FMU of the same
model; FMU3Slave gets and sets every type of the conformance model, and refusals say why.
"""

from __future__ import annotations

import pathlib
import subprocess
import sys
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu
from lxml import etree

LAYER = pathlib.Path(__file__).resolve().parents[2]  # crates/fmi2-export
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


# The examples' FMI 3.0 goldens.
FMI3_GOLDENS = sorted((LAYER / "tests" / "modelDescription" / "fmi3").glob("*.xml"))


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


def test_the_fmi3_validator_rejects_a_broken_description(schema: etree.XMLSchema) -> None:
    """The check can fail: an illegal causality and a 2.0 element are errors in 3.0."""
    xml = (LAYER / "tests" / "modelDescription" / "fmi3" / "Fmi2Conformance.xml").read_bytes()
    broken = xml.replace(b'causality="output"', b'causality="sideways"', 1)
    assert broken != xml and not schema.validate(etree.fromstring(broken))
    broken = xml.replace(b"<Float64 ", b"<Real ", 1)
    assert broken != xml and not schema.validate(etree.fromstring(broken))


def test_packed_fmi3_fmu_validates(schema: etree.XMLSchema, example_fmu3: tuple[str, str]) -> None:
    fmu, _ = example_fmu3
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        check(schema, z.read("modelDescription.xml"), f"{fmu}:modelDescription.xml")
    assert any(n.startswith("binaries/x86_64-linux/") and n.endswith(".so") for n in names), names
    assert validate_fmu(fmu) == []
    cli = pathlib.Path(sys.executable).with_name("fmpy")
    done = subprocess.run([str(cli), "validate", fmu], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def test_simulate_fmu_gives_the_fmi2_results_bit_for_bit(example_fmu3: tuple[str, str]) -> None:
    """fmpy.simulate_fmu on the FMI 3.0 FMU and on its FMI 2.0 twin: the
    same default experiment, every common output column identical."""
    fmu3, fmu2 = example_fmu3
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


def conformance3(fmu: str) -> tuple[FMU3Slave, dict]:
    """An instantiated FMU3Slave of the conformance model, and its variables."""
    md = read_model_description(fmu)
    slave = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="t3")
    slave.instantiate()
    return slave, {v.name: v for v in md.modelVariables}


def test_fmu3slave_gets_and_sets_every_type(conformance3_fmu: str) -> None:
    s, v = conformance3(conformance3_fmu)
    s.setFloat64([v["k"].valueReference], [3.0])
    s.setInt32([v["step_limit"].valueReference], [0])
    s.setBoolean([v["hold"].valueReference], [False])
    s.setString([v["label"].valueReference], ["50% lag"])
    s.enterInitializationMode(startTime=0.0, stopTime=1.0)
    s.exitInitializationMode()
    for k in range(10):
        event, terminate, early, last = s.doStep(currentCommunicationPoint=k * 0.1, communicationStepSize=0.1)
        assert (event, terminate, early) == (False, False, False)
        assert last == pytest.approx((k + 1) * 0.1)
    assert s.getFloat64([v["time"].valueReference]) == [pytest.approx(1.0)]
    assert s.getInt32([v["step_count"].valueReference]) == [10]
    assert s.getString([v["label"].valueReference]) == ["50% lag"]
    assert s.getBoolean([v["positive"].valueReference]) in ([True], [False])
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    x = s.getFloat64([v["x"].valueReference])
    s.freeFMUState(state)
    s.terminate()
    s.reset()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    restored = s.deserializeFMUState(blob)
    s.setFMUState(restored)
    s.freeFMUState(restored)
    assert s.getFloat64([v["x"].valueReference]) == x
    s.terminate()
    s.freeInstance()


def test_refused_calls_raise_and_say_why(conformance3_fmu: str) -> None:
    messages: list[str] = []

    def log(env, status, category, message) -> None:
        messages.append(message.decode())

    fmu = conformance3_fmu
    md = read_model_description(fmu)
    s = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="t3")
    s.instantiate(loggingOn=True, logMessage=log)
    s.setDebugLogging(True, ["logStatusError"])
    v = {x.name: x for x in md.modelVariables}
    with pytest.raises(Exception):
        s.setFloat64([v["time"].valueReference], [1.0])
    assert "independent variable" in messages[-1]
    with pytest.raises(Exception):
        s.setFloat64([v["u"].valueReference], [float("nan")])
    assert "not a finite number" in messages[-1]
    s.freeInstance()
