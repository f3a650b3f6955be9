"""A third-party controller (the plain C FMU tests/fixtures/ThirdPartyBrake.c,
with its own variable names) in place of our ABS, coupled through
examples/third_party_brake.map: the Rust master and scripts/fmpy_study.py
give the same maxima."""
import os
import subprocess
import zipfile

import pytest

import fmpy_study
from conftest import ROOT, run_master


def build_fmu(tmp_path):
    fixtures = os.path.join(str(ROOT), "tests", "fixtures")
    so = os.path.join(str(tmp_path), "ThirdPartyBrake.so")
    subprocess.run([os.environ.get("CC", "cc"), "-shared", "-fPIC", "-O2", "-o", so,
                    os.path.join(fixtures, "ThirdPartyBrake.c"), "-lm"], check=True)
    fmu = os.path.join(str(tmp_path), "ThirdPartyBrake.fmu")
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(os.path.join(fixtures, "ThirdPartyBrake.xml"), "modelDescription.xml")
        z.write(so, "binaries/linux64/ThirdPartyBrake.so")
    return fmu


def test_both_masters_couple_a_third_party_controller(tmp_path, fmus_dir, study_bin):
    fmu = build_fmu(tmp_path)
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
