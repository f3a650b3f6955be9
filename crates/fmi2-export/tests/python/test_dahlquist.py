"""The export layer's second example model, the Reference-FMUs' Dahlquist
test equation der(x) = -k x, through fmpy: simulate_fmu against the analytic
solution x0 exp(-k t) within the error bound of the model's forward Euler
solver (x0 k^2 dt t / 2 at its fixed step dt = 0.1 s), and a hand-written
FMU2Slave master for FMU state, serialization and refusals. Validation and
the default experiment run on it with every example FMU (test_fmpy_examples.py)."""

import shutil

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

from fmu_master import Master

SOLVER_STEP = 0.1  # examples/models/src/dahlquist.rs


@pytest.mark.parametrize("k,x0", [(1.0, 1.0), (0.5, 2.0), (4.0, -3.0)])
def test_simulation_matches_the_analytic_solution(dahlquist_fmu, k: float, x0: float) -> None:
    """x(t) is the Euler recursion and within its bound of x0 exp(-k t)."""
    r = simulate_fmu(dahlquist_fmu, start_values={"k": k, "x0": x0}, output_interval=SOLVER_STEP,
                     stop_time=10.0, output=["x", "der(x)"])
    t, x = r["time"], r["x"]
    assert t[-1] == pytest.approx(10.0)
    euler = x0 * (1.0 - k * SOLVER_STEP) ** np.arange(len(t))
    np.testing.assert_allclose(x, euler, rtol=1e-12, atol=1e-300)
    bound = abs(x0) * k * k * SOLVER_STEP * t / 2.0
    assert np.all(np.abs(x - x0 * np.exp(-k * t)) <= bound + 1e-15)
    assert np.array_equal(r["der(x)"], -k * x)


def test_fmu_state_and_serialization_continue_bit_for_bit(dahlquist_fmu: str) -> None:
    """A saved, serialized and restored state continues exactly as the original."""
    m = Master(dahlquist_fmu)
    m.start(stop=10.0, k=0.7, x0=5.0)
    s = m.slave
    t, _ = m.run(0.0, 20, 0.1)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    _, first = m.run(t, 20, 0.1)
    s.setFMUstate(state)
    _, second = m.run(t, 20, 0.1)
    assert second == first
    restored = s.deSerializeFMUstate(blob)
    s.setFMUstate(restored)
    _, third = m.run(t, 20, 0.1)
    assert third == first
    s.freeFMUstate(state)
    s.freeFMUstate(restored)
    m.close()


def test_refusals_say_why(dahlquist_fmu: str) -> None:
    """k above its range and a wrong GUID are refused with a message."""
    m = Master(dahlquist_fmu)
    m.slave.instantiate(callbacks=m.callbacks)
    with pytest.raises(FMICallException):
        m.slave.setReal([m.vr["k"]], [11.0])
    assert any("above its max" in msg for _, _, msg in m.messages)
    m.slave.freeInstance()
    shutil.rmtree(m.dir, ignore_errors=True)
    bad = Master(dahlquist_fmu, guid="{00000000-0000-0000-0000-000000000000}")
    with pytest.raises(Exception):
        bad.slave.instantiate(callbacks=bad.callbacks)
    assert any("GUID" in msg for _, _, msg in bad.messages)
    shutil.rmtree(bad.dir, ignore_errors=True)
