"""fmpy round trips of the layer's example FMUs: validation and simulation with the default
experiment of every example, and a hand-written FMU2Slave master on the conformance model (FMU
state, serialization, reset, refusals with their reasons, fmi2Discard, a panic in the model,
log categories)."""

import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    fmi2Discard,
    fmi2Error,
    fmi2LastSuccessfulTime,
    fmi2Terminated,
)
from fmpy.validation import validate_fmu
from fmu_master import Master


def test_validate_finds_no_problem(example_fmu: str) -> None:
    assert validate_fmu(example_fmu) == []
    # the command line too: it exits with the number of problems
    cli = pathlib.Path(sys.executable).with_name("fmpy")
    done = subprocess.run([str(cli), "validate", example_fmu], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def test_simulate_default_experiment(example_fmu: str) -> None:
    md = read_model_description(example_fmu)
    result = simulate_fmu(example_fmu)
    de = md.defaultExperiment
    assert result["time"][0] == pytest.approx(float(de.startTime))
    assert result["time"][-1] == pytest.approx(float(de.stopTime), rel=1e-9)
    for name in result.dtype.names:
        if result[name].dtype.kind == "f":
            assert np.all(np.isfinite(result[name])), name


def test_simulation_matches_the_closed_form(conformance_fmu):
    k, u, x0 = 3.0, 0.5, 0.2
    r = simulate_fmu(conformance_fmu, start_values={"k": k, "u": u, "x0": x0, "gain": 2.0},
                     output_interval=0.01, output=["x", "y", "step_count"])
    exact = u / k + (x0 - u / k) * np.exp(-k * r["time"])
    assert np.max(np.abs(r["x"] - exact)) < 1e-12
    assert np.array_equal(r["y"], 2.0 * r["x"])
    assert r["step_count"][-1] == 200


def test_fmu_state_get_set_serialize_and_reset(conformance_fmu):
    m = Master(conformance_fmu)
    m.start(k=1.5)
    s = m.slave
    t, _ = m.run(0.0, 50, 0.01, u=True)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    t1, first = m.run(t, 50, 0.01, u=True)
    s.setFMUstate(state)
    _, second = m.run(t, 50, 0.01, u=True)
    assert second == first  # bit for bit
    restored = s.deSerializeFMUstate(blob)
    s.setFMUstate(restored)
    _, third = m.run(t, 50, 0.01, u=True)
    assert third == first
    s.freeFMUstate(state)
    s.freeFMUstate(restored)
    # variable step sizes
    t, _ = m.run(t1, 3, 0.05)
    t, _ = m.run(t, 1, 0.003)
    s.reset()
    s.setupExperiment(startTime=0.0, stopTime=2.0)
    s.enterInitializationMode()
    assert m.real("k") == 2.0  # start value again
    assert m.real("u") == 1.0
    s.exitInitializationMode()
    assert m.real("x") == 0.0
    m.close()


def test_hundred_instances_in_one_process(conformance_fmu):
    for i in range(100):
        m = Master(conformance_fmu)
        m.start(k=1.0 + i)
        m.run(0.0, 3, 0.1)
        m.close()


def test_wrong_guid_is_refused(conformance_fmu):
    m = Master(conformance_fmu, guid="{00000000-0000-0000-0000-000000000000}")
    with pytest.raises(Exception):
        m.slave.instantiate(callbacks=m.callbacks)
    assert any("GUID" in msg for _, _, msg in m.messages)
    shutil.rmtree(m.dir, ignore_errors=True)


def test_refused_values_and_illegal_calls_say_why(conformance_fmu):
    m = Master(conformance_fmu)
    m.start()
    s = m.slave
    for bad in (float("nan"), float("inf")):
        with pytest.raises(FMICallException) as e:
            s.setReal([m.vr["u"]], [bad])
        assert e.value.status == fmi2Error
    with pytest.raises(FMICallException):
        s.setReal([m.vr["k"]], [3.0])  # fixed parameter after initialization
    with pytest.raises(FMICallException):
        s.setReal([m.vr["u"]], [2e6])  # above max
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.1)
    msgs = " | ".join(msg for _, _, msg in m.messages)
    assert "not a finite number" in msgs and "may not be set" in msgs
    assert "above its max" in msgs and "does not match" in msgs
    m.close()


def test_discard_then_status(conformance_fmu):
    m = Master(conformance_fmu)
    m.start(step_limit=3)
    s = m.slave
    m.run(0.0, 3, 0.1)
    with pytest.raises(FMICallException) as e:
        s.doStep(currentCommunicationPoint=0.3, communicationStepSize=0.1)
    assert e.value.status == fmi2Discard
    assert s.getBooleanStatus(fmi2Terminated)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(0.3)
    m.close()


def test_panic_in_model_is_an_error_not_a_crash(conformance_fmu):
    m = Master(conformance_fmu)
    m.start()
    s = m.slave
    m.run(0.0, 2, 0.1)
    m.set(fault=2)
    with pytest.raises(FMICallException) as e:
        s.doStep(currentCommunicationPoint=0.2, communicationStepSize=0.1)
    assert e.value.status == fmi2Error
    assert any("panic" in msg for _, _, msg in m.messages)
    s.reset()  # the instance is usable again
    s.setupExperiment(startTime=0.0, stopTime=1.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    m.run(0.0, 2, 0.1)
    m.close()


def test_log_categories_and_percent_in_messages(conformance_fmu):
    m = Master(conformance_fmu, logging_on=True)
    m.start(label="100% sure %s %n")
    s = m.slave
    assert any(cat == "logModel" and "100% sure %s %n" in msg for _, cat, msg in m.messages)
    s.setDebugLogging(False, [])
    n = len(m.messages)
    m.run(0.0, 2, 0.1)
    assert len(m.messages) == n  # nothing logged with logging off
    s.setDebugLogging(True, ["logCalls"])
    m.run(0.2, 1, 0.1)
    assert any(cat == "logCalls" and "fmi2DoStep" in msg for _, cat, msg in m.messages[n:])
    assert not any(cat == "logModel" for _, cat, msg in m.messages[n:])
    with pytest.raises(FMICallException):
        s.setDebugLogging(True, ["noSuchCategory"])
    m.close()
