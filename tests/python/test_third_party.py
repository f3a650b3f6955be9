"""A third-party controller (the plain C FMU tests/fixtures/ThirdPartyBrake.c,
with its own variable names) in place of our ABS, coupled through
examples/third_party_brake.map: the Rust master and vdcs_crash.fmpy_master
give the same maxima."""
import os

import pytest

from vdcs_crash.testing.checkout import ROOT, run_master
from vdcs_crash import fmpy_master as fmpy_study
from vdcs_crash.testing.fixtures import third_party_brake


def test_both_masters_couple_a_third_party_controller(tmp_path, fmus_dir, study_bin):
    fmu = third_party_brake(tmp_path, ROOT / "tests" / "fixtures")
    mapping = os.path.join(str(ROOT), "examples", "third_party_brake.map")
    out = tmp_path / "out"
    study, runs = run_master(study_bin, fmus_dir, out, "--no-ssp", "--scenarios", "full", "--cases", "abs",
                             "--speeds", "55", "--controller-fmu", fmu, "--mapping", mapping)
    s = fmpy_study.Study(fmus_dir, controller_fmu=fmu, replaces="abs", mapping=mapping)
    try:
        py = fmpy_study.run(s, "full", "abs", 55.0)
    finally:
        s.close()
    assert py["v0"] == float(runs[0]["v0_m_s"])
    # The C brake's fixed torques slowed the car before the impact.
    assert py["v0"] > 55.0 / 3.6 + 2.0
    assert abs(py["impact_speed"] - 55.0 / 3.6) < 1e-3
    for c in fmpy_study.STUDY_COLUMNS:
        assert py[c] == pytest.approx(float(study[0][c]), rel=1e-9, abs=1e-12), c
