"""The generated SSP files: valid against the SSP 1.0 schema (fmpy reads and
validates them) and, run by fmpy's SSP runner, equal to the study's master.

fmpy.ssp runs a fixed-step Jacobi loop with time += step, starts every
connector at 0 and ignores the parameters written in the .ssd. So the
parameters are passed as a parameter set, and the master is run with
--zero-first-inputs (its inputs are 0 during the first step too) and a
fixed end time. What remains is fmpy's accumulated time (time += step),
which the FMUs see only as the communication point: they integrate over
the step size, so the results agree to rounding (checked to 1e-9)."""
import os
import zipfile

import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

from conftest import run_master

T_END = 1.8
STEP = 1e-3
MAXIMA = {"max_deformation_m": ("plant.max_crush", 1.0), "max_deceleration_g": ("plant.max_decel_g", 1.0),
          "max_pitch_deg": ("plant.max_pitch", 57.29577951308232),
          "max_pitch_acc_deg_s2": ("plant.max_pitch_acc", 57.29577951308232)}


CASES = {
    # case: (components, connections: ABS 4 wheel speeds + speed in, 4 torques
    # back; AS pitch, pitch rate, 4 deflections, speed in, 4 forces back)
    "abs": ({"plant", "abs"}, 9),
    "anti_pitch": ({"plant", "abs", "suspension"}, 9 + 11),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_ssp_runs_in_fmpy_like_the_master(tmp_path, fmus_dir, study_bin, case):
    study, runs = run_master(study_bin, fmus_dir, tmp_path, "--scenarios", "full", "--cases", case, "--speeds", "70",
                             "--t-end", str(T_END), "--zero-first-inputs")
    ssp = os.path.join(str(tmp_path), "ssp", case + ".ssp")
    components, n_connections = CASES[case]
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
    assert {"SystemStructure.ssd", "resources/CrashPlant.fmu", "resources/AbsController.fmu"} <= names
    ssd = read_ssd(ssp, validate=True)
    assert {c.name for c in ssd.system.elements} == components
    assert len(ssd.system.connections) == n_connections

    # The parameters written in the file, which fmpy would ignore, given to
    # it as a parameter set: this checks that the file records the run.
    r = runs[0]
    written = []
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for ps in b.parameterValues:
                written += [Parameter(name=c.name + "." + p.name, type=p.type, value=p.value) for p in ps.parameters]
    values = {p.name: p.value for p in written}
    assert values["plant.scenario"] == "0"
    if case == "anti_pitch":
        assert values["suspension.mode"] == "1"
    assert float(values["plant.v0"]) == float(r["v0_m_s"])
    assert float(values["plant.d0"]) == float(r["d0_m"])
    params = ParameterSet(name="run", parameters=written)
    # Stop half a step early: fmpy loops while time < stop_time with an
    # accumulated time, which would otherwise add a step.
    res = simulate_ssp(ssp, stop_time=T_END - STEP / 2, step_size=STEP, parameter_set=params)
    assert len(res) == round(T_END / STEP)
    last = res[-1]
    for col, (var, factor) in MAXIMA.items():
        assert abs(last[var]) * factor == pytest.approx(float(study[0][col]), rel=1e-9), col
    assert float(study[0]["max_deformation_m"]) > 0.5


# Every case's SSP file through scripts/ssp_fmpy.py, the call the README
# gives: the file's own parameters applied, the master's cell reproduced.
EVERY_CASE = {"free_rolling": {"plant"}, "abs": {"plant", "abs"},
              "anti_pitch": {"plant", "abs", "suspension"}, "under_pitch": {"plant", "abs", "suspension"}}


@pytest.mark.parametrize("case", sorted(EVERY_CASE))
def test_the_readme_call_reproduces_every_cases_cell(tmp_path, fmus_dir, study_bin, case):
    """ssp_fmpy.simulate on the SSP of a --zero-first-inputs study gives the study's maxima to 1e-9."""
    import ssp_fmpy

    study, runs = run_master(study_bin, fmus_dir, tmp_path, "--scenarios", "full", "--cases", case, "--speeds", "70",
                             "--t-end", str(T_END), "--zero-first-inputs")
    ssp = os.path.join(str(tmp_path), "ssp", case + ".ssp")
    assert {c.name for c in read_ssd(ssp).system.elements} == EVERY_CASE[case]
    values = {p.name: p.value for p in ssp_fmpy.parameter_set(ssp).parameters}
    assert float(values["plant.v0"]) == float(runs[0]["v0_m_s"])
    if case in ("anti_pitch", "under_pitch"):
        assert values["suspension.mode"] == ("1" if case == "anti_pitch" else "2")
    got = ssp_fmpy.maxima(ssp_fmpy.simulate(ssp, stop_time=T_END, step=STEP))
    for col, v in got.items():
        assert v == pytest.approx(float(study[0][col]), rel=1e-9), col


def test_without_its_bindings_fmpy_never_reaches_the_barrier(tmp_path, fmus_dir, study_bin):
    """What the README warns of: simulate_ssp alone ignores the parameters: the braked car keeps
    the plant's default v0, d0 (free rolling's) and stops short of the barrier; the README's call does not."""
    import ssp_fmpy

    run_master(study_bin, fmus_dir, tmp_path, "--scenarios", "full", "--cases", "abs", "--speeds", "70",
               "--t-end", str(T_END))
    ssp = os.path.join(str(tmp_path), "ssp", "abs.ssp")
    res = simulate_ssp(ssp, stop_time=T_END - STEP / 2, step_size=STEP)
    assert res["plant.max_crush"][-1] == 0.0
    assert ssp_fmpy.simulate(ssp, stop_time=T_END)["plant.max_crush"][-1] > 0.5
