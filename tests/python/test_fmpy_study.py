"""vdcs_crash.fmpy_master (fmpy's FMU2Slave) against the study's own master:
same step, same coupling, same solver and rest rule -> the same maxima to a
relative 1e-9, one case per scenario."""
import pytest

from vdcs_crash import fmpy_master as fmpy_study
from vdcs_crash.testing.checkout import run_master

COLUMNS = fmpy_study.STUDY_COLUMNS


@pytest.mark.parametrize("scenario,case,speed", [("full", "abs", 40.0), ("offset", "under_pitch", 55.0)])
def test_fmpy_matches_the_master(tmp_path, fmus_dir, study_bin, scenario, case, speed):
    study, runs = run_master(study_bin, fmus_dir, tmp_path, "--no-ssp", "--scenarios", scenario, "--cases", case,
                             "--speeds", "%g" % speed)
    assert len(study) == 1 and len(runs) == 1
    rust, rust_run = study[0], runs[0]
    s = fmpy_study.Study(fmus_dir)
    try:
        py = fmpy_study.run(s, scenario, case, speed)
    finally:
        s.close()
    # Same solver, same arithmetic: the same initial conditions.
    assert py["v0"] == pytest.approx(float(rust_run["v0_m_s"]), rel=1e-12)
    assert py["d0"] == pytest.approx(float(rust_run["d0_m"]), rel=1e-12)
    assert py["end_time"] == pytest.approx(float(rust_run["end_time_s"]), abs=1e-12)
    # The run is a real crash at the nominal speed: within the requirement,
    # or, where the ABS staircase of v(1.5 s; v0) has no initial speed that
    # close (full ABS at 40 km/h: 5e-3 m/s, which runs.csv and the report
    # list), the master's best point, within the usable bound.
    err = py["impact_speed"] - speed / 3.6
    assert err == pytest.approx(float(rust_run["impact_speed_error_m_s"]), abs=1e-12)
    assert abs(err) < fmpy_study.SPEED_USABLE
    if abs(err) >= fmpy_study.SPEED_REQUIRED:
        assert int(rust_run["solver_evaluations"]) > fmpy_study.SCAN_POINTS, "only after the scan"
    assert float(rust["max_deformation_m"]) > 0.1
    for c in COLUMNS:
        assert py[c] == pytest.approx(float(rust[c]), rel=1e-9, abs=1e-12), c
    if scenario == "full":
        assert all(float(rust[c]) == 0.0 for c in COLUMNS[4:])
    else:
        assert float(rust["max_yaw_deg"]) > 0.0


def test_command_line_writes_the_run_as_json(tmp_path, fmus_dir):
    out = tmp_path / "run.json"
    assert fmpy_study.main(["--fmus", fmus_dir, "--scenario", "full", "--case", "free_rolling", "--speed", "25",
                            "--json", str(out)]) == 0
    import json
    r = json.loads(out.read_text())
    assert r["case"] == "free_rolling" and r["came_to_rest"]
    # Free rolling, no rolling resistance: the initial speed is the impact speed.
    assert r["v0"] == pytest.approx(25 / 3.6, abs=1e-9)
    assert r["d0"] == pytest.approx(1.5 * 25 / 3.6, rel=1e-6)
    assert 0.1 < r["max_deformation_m"] < 0.5 and r["max_yaw_deg"] == 0.0
