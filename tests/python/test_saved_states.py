"""FMU states serialized by an earlier build (issue #28, gap 1).

tests/fixtures/states/ holds, for each of the three FMUs, a state that
fmi2SerializeFMUstate wrote (the plant in the middle of a 70 km/h crash,
the controllers mid-run) and the outputs one communication step after it.
Today's FMUs must either restore it bit for bit -- the same outputs after
the same step -- or refuse it with a reason that names what changed (the
format version of the layer's framing, or the GUID of the model). A change
of the state's layout that neither bumps STATE_FORMAT_VERSION nor changes
the GUID fails here. After a deliberate change, refresh the fixtures:

    UPDATE_STATE_FIXTURES=1 python -m pytest tests/python/test_saved_states.py
"""
from __future__ import annotations

import importlib.util
import json
import os
from types import ModuleType

import pytest

from vdcs_crash.testing.checkout import ROOT


def _layer_helper(name: str) -> ModuleType:
    """A helper module of the FMI layer's own tests (crates/fmi2-export/tests/python), loaded
    from its file: the project builds on the layer, never the other way round, and the layer's
    tests are not a package this one could import."""
    path = ROOT / "crates" / "fmi2-export" / "tests" / "python" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"fmi2_export_tests_{name}", path)
    assert spec is not None and spec.loader is not None, path
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


Master = _layer_helper("fmu_master").Master

FIXTURES = ROOT / "tests" / "fixtures" / "states"
H = 1e-3
# model: (parameters, communication steps before the state is saved)
RUNS = {
    "CrashPlant": ({"v0": 70 / 3.6, "d0": 1.5 * 70 / 3.6}, 1550),  # 50 ms into the crash
    "AbsController": ({}, 200),
    "ActiveSuspension": ({"mode": 2, "impact_speed": 70 / 3.6}, 200),
}


def inputs(m: Master, k: int) -> dict[str, float]:
    """Deterministic values for every Real input of a controller at step k;
    the plant rolls free (it reaches the barrier at 1.5 s)."""
    out = {}
    if m.md.modelName == "CrashPlant":
        return out
    for i, v in enumerate(m.md.modelVariables):
        if v.causality == "input" and v.type == "Real":
            out[v.name] = 0.5 * (i + 1) + 0.01 * k if "torque" not in v.name else 100.0 * (i + 1)
    return out


def outputs(m: Master) -> dict[str, str]:
    names = [v.name for v in m.md.modelVariables if v.causality == "output" and v.type == "Real"]
    return {n: m.real(n).hex() for n in names}


def run(model: str, fmus_dir: str) -> Master:
    m = Master(f"{fmus_dir}/{model}.fmu", logging_on=True)
    params, _ = RUNS[model]
    m.start(stop=10.0, **params)
    return m


def regenerate(model: str, fmus_dir: str) -> None:
    params, n = RUNS[model]
    m = run(model, fmus_dir)
    for k in range(n):
        m.set(**inputs(m, k))
        m.slave.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    blob = m.slave.serializeFMUstate(m.slave.getFMUstate())
    m.set(**inputs(m, n))
    m.slave.doStep(currentCommunicationPoint=n * H, communicationStepSize=H)
    (FIXTURES / f"{model}.state").write_bytes(bytes(blob))
    (FIXTURES / f"{model}.json").write_text(json.dumps(
        {"guid": m.md.guid, "steps": n, "outputs": outputs(m)}, indent=1, sort_keys=True) + "\n")
    m.close()


@pytest.mark.parametrize("model", sorted(RUNS))
def test_a_state_of_an_earlier_build_restores_bit_for_bit_or_is_refused_with_its_reason(model, fmus_dir):
    if os.environ.get("UPDATE_STATE_FIXTURES"):
        regenerate(model, fmus_dir)
    blob = (FIXTURES / f"{model}.state").read_bytes()
    saved = json.loads((FIXTURES / f"{model}.json").read_text())
    m = run(model, fmus_dir)
    try:
        try:
            state = m.slave.deSerializeFMUstate(blob)
            m.slave.setFMUstate(state)
        except Exception as e:  # fmpy raises on fmi2Error
            reasons = " ".join(msg for _, _, msg in m.messages)
            assert "format version" in reasons or "GUID" in reasons, (e, reasons)
            assert m.md.guid != saved["guid"] or "format version" in reasons, \
                "the same GUID refused without naming the format version: " + reasons
            return
        n = saved["steps"]
        m.set(**inputs(m, n))
        m.slave.doStep(currentCommunicationPoint=n * H, communicationStepSize=H)
        got = outputs(m)
        assert got == saved["outputs"]
        if model == "CrashPlant":
            assert float.fromhex(got["max_crush"]) > 0.3, "the saved plant is in the crash"
    finally:
        m.close()


def test_the_fixtures_are_states_of_todays_fmus(fmus_dir):
    """Today's fixtures were written by today's FMUs: each restores (the
    refusal branch above is for the builds that come after)."""
    from fmpy import read_model_description
    for model in RUNS:
        saved = json.loads((FIXTURES / f"{model}.json").read_text())
        assert saved["guid"] == read_model_description(f"{fmus_dir}/{model}.fmu").guid, model
