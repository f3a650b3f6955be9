"""The generated SSP files: valid against the SSP 1.0 schema (fmpy reads and
validates them) and, run by fmpy's SSP runner, equal to the study's master.

fmpy.ssp runs a fixed-step Jacobi loop with time += step, starts every
connector at 0 and ignores the parameters written in the .ssd. So the
parameters are passed as a parameter set, and the master is run with
--zero-first-inputs (its inputs are 0 during the first step too) and a
fixed end time. What remains is fmpy's accumulated time (time += step),
which the FMUs see only as the communication point: they integrate over
the step size, so the results agree to rounding (checked to 1e-9)."""
import io
import os
import pathlib
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

from vdcs_crash.testing.checkout import run_master

T_END = 1.8
STEP = 1e-3
MAXIMA = {"max_deformation_m": ("plant.max_crush", 1.0), "max_deceleration_g": ("plant.max_decel_g", 1.0),
          "max_pitch_deg": ("plant.max_pitch", 57.29577951308232),
          "max_pitch_acc_deg_s2": ("plant.max_pitch_acc", 57.29577951308232)}


CASES = {
    # case: (components, connections: ABS 4 wheel speeds + speed in, 4 torques
    # back; AS pitch, pitch rate, 4 deflections, speed in, 4 forces back)
    "free_rolling": ({"plant"}, 0),
    "abs": ({"plant", "abs"}, 9),
    "anti_pitch": ({"plant", "abs", "suspension"}, 9 + 11),
    "under_pitch": ({"plant", "abs", "suspension"}, 9 + 11),
}


NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
      "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"}


def check_openmodelica_annotation(ssp):
    """OMSimulator makes the root System a co-simulation system only from
    OpenModelica's vendor annotation (issue #29): the System's Annotations
    hold an ssc:Annotation type="org.openmodelica" whose
    oms:SimulationInformation names its fixed-step master at the study's step."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    system = root.find("ssd:System", NS)
    assert list(system)[-1].tag == "{%s}Annotations" % NS["ssd"], "Annotations is the System's last child"
    annotations = system.findall("ssd:Annotations/ssc:Annotation", NS)
    assert [a.get("type") for a in annotations] == ["org.openmodelica"]
    masters = annotations[0].findall("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", NS)
    assert len(masters) == 1
    assert masters[0].get("description") == "oms-ma"
    assert float(masters[0].get("stepSize")) == STEP


def check_declared_dependencies(ssp, resources):
    """Every output of the FMUs in the SSP declares its dependencies, all
    empty: none reads an input without a step (tests/output_dependencies.rs
    measures it through the C ABI). Read from the XML, since fmpy does not
    tell an empty attribute from a missing one."""
    with zipfile.ZipFile(ssp) as z:
        for r in resources:
            with zipfile.ZipFile(io.BytesIO(z.read("resources/" + r))) as fmu:
                md = ET.fromstring(fmu.read("modelDescription.xml"))
            outputs = md.findall("ModelStructure/Outputs/Unknown")
            assert outputs, r
            assert all(u.get("dependencies") == "" for u in outputs), r


def read_back(tmp_path, fmus_dir, study_bin, case, components, n_connections, *args, scenario="full", speed="70",
              resources=("CrashPlant.fmu",)):
    """Run the master on one case with `args`, check the case's .ssp (its members, elements and
    connections), run it in fmpy with the parameters it records, and require fmpy's maxima to be
    the master's. Returns the recorded parameters by component.name."""
    study, runs = run_master(study_bin, fmus_dir, tmp_path, "--scenarios", scenario, "--cases", case,
                             "--speeds", speed, "--t-end", str(T_END), "--zero-first-inputs", *args)
    ssp = os.path.join(str(tmp_path), "ssp", case + ".ssp")
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
    assert {"SystemStructure.ssd"} | {"resources/" + r for r in resources} == names
    ssd = read_ssd(ssp, validate=True)
    check_openmodelica_annotation(ssp)
    check_declared_dependencies(ssp, resources)
    assert {c.name for c in ssd.system.elements} == components
    assert len(ssd.system.connections or []) == n_connections

    # The parameters written in the file, which fmpy would ignore, given to
    # it as a parameter set: this checks that the file records the run.
    r = runs[0]
    written = []
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for ps in b.parameterValues:
                written += [Parameter(name=c.name + "." + p.name, type=p.type, value=p.value) for p in ps.parameters]
    values = {p.name: p.value for p in written}
    assert values["plant.scenario"] == {"full": "0", "offset": "1"}[scenario]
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
    assert float(study[0]["max_deformation_m"]) > 0.2
    return values, study[0]


RESOURCES = {"free_rolling": ("CrashPlant.fmu",), "abs": ("CrashPlant.fmu", "AbsController.fmu"),
             "anti_pitch": ("CrashPlant.fmu", "AbsController.fmu", "ActiveSuspension.fmu"),
             "under_pitch": ("CrashPlant.fmu", "AbsController.fmu", "ActiveSuspension.fmu")}


@pytest.mark.parametrize("case", sorted(CASES))
def test_ssp_runs_in_fmpy_like_the_master(tmp_path, fmus_dir, study_bin, case):
    values, _ = read_back(tmp_path, fmus_dir, study_bin, case, *CASES[case], resources=RESOURCES[case])
    mode = {"anti_pitch": "1", "under_pitch": "2"}.get(case)
    assert values.get("suspension.mode") == mode
    if mode:
        assert float(values["suspension.impact_speed"]) == pytest.approx(70 / 3.6, rel=1e-15)


def test_the_offset_ssp_records_the_offset_scenario(tmp_path, fmus_dir, study_bin):
    _, row = read_back(tmp_path, fmus_dir, study_bin, "abs", *CASES["abs"], scenario="offset", speed="55",
                       resources=RESOURCES["abs"])
    assert row["scenario"] == "offset"


def test_set_overrides_are_recorded_in_the_ssp(tmp_path, fmus_dir, study_bin):
    values, row = read_back(tmp_path, fmus_dir, study_bin, "under_pitch", *CASES["under_pitch"],
                            "--set", "plant.mu_o=0.75", "--set", "abs.slip_high=0.25",
                            "--set", "suspension.target_pitch_gain=0.5", resources=RESOURCES["under_pitch"])
    assert float(values["plant.mu_o"]) == 0.75
    assert float(values["abs.slip_high"]) == 0.25
    assert float(values["suspension.target_pitch_gain"]) == 0.5
    # and they changed the run: the default study's row differs
    plain, _ = run_master(study_bin, fmus_dir, tmp_path / "plain", "--no-ssp", "--scenarios", "full", "--cases",
                          "under_pitch", "--speeds", "70", "--t-end", str(T_END), "--zero-first-inputs")
    assert float(plain[0]["max_pitch_deg"]) != float(row["max_pitch_deg"])


def test_a_user_controller_fmu_is_in_the_ssp_with_its_mapping(tmp_path, fmus_dir, study_bin):
    from vdcs_crash.testing.fixtures import third_party_brake
    fmu = third_party_brake(tmp_path, pathlib.Path(__file__).parents[1] / "fixtures")
    mapping = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "third_party_brake.map")
    values, _ = read_back(tmp_path / "out", fmus_dir, study_bin, "abs", {"plant", "abs"}, 1 + 4,
                          "--controller-fmu", fmu, "--mapping", mapping, speed="55",
                          resources=("CrashPlant.fmu", "ThirdPartyBrake.fmu"))
    # the mapping's `set` lines are the controller's parameters
    assert (float(values["abs.front_torque"]), float(values["abs.rear_torque"]), float(values["abs.tau"])) == \
        (1500.0, 600.0, 0.02)



# Every case's SSP file through vdcs_crash.ssp, the call the README
# gives: the file's own parameters applied, the master's cell reproduced.
EVERY_CASE = {"free_rolling": {"plant"}, "abs": {"plant", "abs"},
              "anti_pitch": {"plant", "abs", "suspension"}, "under_pitch": {"plant", "abs", "suspension"}}


@pytest.mark.parametrize("case", sorted(EVERY_CASE))
def test_the_readme_call_reproduces_every_cases_cell(tmp_path, fmus_dir, study_bin, case):
    """ssp_fmpy.simulate on the SSP of a --zero-first-inputs study gives the study's maxima to 1e-9."""
    from vdcs_crash import ssp as ssp_fmpy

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
    from vdcs_crash import ssp as ssp_fmpy

    run_master(study_bin, fmus_dir, tmp_path, "--scenarios", "full", "--cases", "abs", "--speeds", "70",
               "--t-end", str(T_END))
    ssp = os.path.join(str(tmp_path), "ssp", "abs.ssp")
    res = simulate_ssp(ssp, stop_time=T_END - STEP / 2, step_size=STEP)
    assert res["plant.max_crush"][-1] == 0.0
    assert ssp_fmpy.simulate(ssp, stop_time=T_END)["plant.max_crush"][-1] > 0.5


# ---- the SSP files of a study through FMI 3.0 (`study --fmi 3`, issue #25) ----
def study_ssp(study_bin, fmus, out, case, *args, speed="70"):
    """A --zero-first-inputs study of one case (fixed end) and its .ssp: (study rows, path)."""
    study, _ = run_master(study_bin, fmus, out, "--scenarios", "full", "--cases", case, "--speeds", speed,
                          "--t-end", str(T_END), "--zero-first-inputs", *args)
    return study, os.path.join(str(out), "ssp", case + ".ssp")


def members(ssp):
    """The .ssd's bytes and the FMU files in resources/ by name."""
    with zipfile.ZipFile(ssp) as z:
        return z.read("SystemStructure.ssd"), {n: z.read(n) for n in z.namelist() if n.endswith(".fmu")}


@pytest.mark.parametrize("case", sorted(CASES))
def test_an_fmi3_study_writes_the_ssp_with_its_fmi3_fmus_and_fmpy_runs_it(tmp_path, fmus_dir, fmus3_dir,
                                                                         study_bin, case):
    """The --fmi 3 file: the FMI 2.0 file's .ssd byte for byte (SSP 1.0's connector and parameter
    types are not FMI's, the components name the same resources/<id>.fmu), the FMI 3.0 FMUs
    inside; fmpy reads and validates it, and vdcs_crash.ssp.simulate runs it (fmpy's loop, with
    FMU3Slave) to the FMI 2.0 file's results under fmpy's own runner, bit for bit."""
    from vdcs_crash import ssp as ssp_fmpy

    study2, ssp2 = study_ssp(study_bin, fmus_dir, tmp_path / "2", case)
    study3, ssp3 = study_ssp(study_bin, fmus3_dir, tmp_path / "3", case, "--fmi", "3")
    assert study3 == study2
    (ssd2, fmus2), (ssd3, fmus3) = members(ssp2), members(ssp3)
    assert ssd3 == ssd2
    assert sorted(fmus3) == sorted(fmus2) == ["resources/" + r for r in sorted(RESOURCES[case])]
    for name, data in fmus3.items():
        assert data == pathlib.Path(fmus3_dir, os.path.basename(name)).read_bytes(), name
    assert set(ssp_fmpy.fmi_versions(ssp3).values()) == {"3.0"}
    ssd = read_ssd(ssp3, validate=True)
    assert {c.name for c in ssd.system.elements} == CASES[case][0]
    check_openmodelica_annotation(ssp3)
    for data in fmus3.values():  # FMI 3.0's ModelStructure: Output elements, all without dependencies
        with zipfile.ZipFile(io.BytesIO(data)) as fmu:
            outputs = ET.fromstring(fmu.read("modelDescription.xml")).findall("ModelStructure/Output")
        assert outputs and all(u.get("dependencies") == "" for u in outputs)

    fmpy2 = simulate_ssp(ssp2, stop_time=T_END - STEP / 2, step_size=STEP, parameter_set=ssp_fmpy.parameter_set(ssp2))
    got3 = ssp_fmpy.simulate(ssp3, stop_time=T_END, step=STEP)
    assert got3.dtype == fmpy2.dtype and got3.tobytes() == fmpy2.tobytes()
    for col, v in ssp_fmpy.maxima(got3).items():
        assert v == pytest.approx(float(study3[0][col]), rel=1e-9), col


def test_run_ssp_is_fmpys_runner_bit_for_bit(tmp_path, fmus_dir, study_bin):
    """vdcs_crash.ssp.run_ssp on an FMI 2.0 file: fmpy's simulate_ssp's array, every bit (the
    loop that runs the FMI 3.0 files is fmpy's)."""
    from vdcs_crash import ssp as ssp_fmpy

    _, ssp = study_ssp(study_bin, fmus_dir, tmp_path, "under_pitch", "--set", "plant.mu_o=0.75")
    params = ssp_fmpy.parameter_set(ssp)
    want = simulate_ssp(ssp, stop_time=T_END - STEP / 2, step_size=STEP, parameter_set=params)
    got = ssp_fmpy.run_ssp(ssp, stop_time=T_END - STEP / 2, step_size=STEP, parameter_set=params)
    assert got.dtype == want.dtype and got.tobytes() == want.tobytes()
    assert want["plant.max_crush"][-1] > 0.5


def test_fmpys_own_runner_cannot_load_the_fmi3_fmus(tmp_path, fmus3_dir, study_bin):
    """Why vdcs_crash.ssp runs the --fmi 3 files itself: fmpy 0.3's simulate_ssp loads every
    FMU as FMI 2.0 (FMU2Slave), which looks for binaries/linux64/, not FMI 3.0's
    binaries/x86_64-linux/. Should fmpy learn FMI 3.0 here, this fails and run_ssp can go."""
    from vdcs_crash import ssp as ssp_fmpy

    _, ssp = study_ssp(study_bin, fmus3_dir, tmp_path, "abs", "--fmi", "3")
    with pytest.raises(Exception, match="Cannot find shared library"):
        simulate_ssp(ssp, stop_time=T_END - STEP / 2, step_size=STEP, parameter_set=ssp_fmpy.parameter_set(ssp))


def test_a_user_fmi2_controller_beside_our_fmi3_plant_in_one_ssp(tmp_path, fmus_dir, fmus3_dir, study_bin):
    """--fmi 3 with a user's FMI 2.0 controller (the third-party C brake): the file holds both
    versions, simulate runs each through its own slave, and the results are the FMI 2.0 study's
    file under fmpy's runner, bit for bit."""
    from vdcs_crash import ssp as ssp_fmpy
    from vdcs_crash.testing.fixtures import third_party_brake

    fmu = third_party_brake(tmp_path, pathlib.Path(__file__).parents[1] / "fixtures")
    mapping = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "third_party_brake.map")
    ctl = ("--controller-fmu", fmu, "--mapping", mapping)
    _, ssp2 = study_ssp(study_bin, fmus_dir, tmp_path / "2", "abs", *ctl, speed="55")
    _, ssp3 = study_ssp(study_bin, fmus3_dir, tmp_path / "3", "abs", "--fmi", "3", *ctl, speed="55")
    assert ssp_fmpy.fmi_versions(ssp3) == {"resources/CrashPlant.fmu": "3.0", "resources/ThirdPartyBrake.fmu": "2.0"}
    want = simulate_ssp(ssp2, stop_time=T_END - STEP / 2, step_size=STEP, parameter_set=ssp_fmpy.parameter_set(ssp2))
    got = ssp_fmpy.simulate(ssp3, stop_time=T_END, step=STEP)
    assert got.tobytes() == want.tobytes() and got["plant.max_crush"][-1] > 0.2
