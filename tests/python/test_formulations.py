"""The plant's two formulations through the C ABI: fmpy, the sweeps and the
study select them with the `formulation` parameter, and they agree."""
from __future__ import annotations

import csv
import pathlib
import subprocess

import pytest
from fmpy import read_model_description, simulate_fmu

from vdcs_crash.testing.checkout import SWEEP, run_master

METRICS = ["max_deformation_m", "max_deceleration_g", "max_pitch_deg", "max_pitch_acc_deg_s2",
           "max_yaw_deg", "max_yaw_rate_deg_s", "max_yaw_acc_deg_s2"]


def test_the_description_names_both_formulations_and_the_paper_is_the_default(fmus_dir: str) -> None:
    md = read_model_description(f"{fmus_dir}/CrashPlant.fmu")
    v = {x.name: x for x in md.modelVariables}
    f = v["formulation"]
    assert (f.type, f.causality, f.variability, f.start) == ("Integer", "parameter", "fixed", "1")
    assert "1 = the paper" in f.description and "2 = rigid body" in f.description
    for name, unit in (("energy_residual", "J"), ("max_energy_residual", "1")):
        assert v[name].causality == "output" and v[name].unit == unit


def test_fmpy_runs_both_and_only_the_rigid_body_conserves_energy(fmus_dir: str) -> None:
    """Offset, free rolling at 55 km/h in fmpy's own CS loop: the two
    formulations give different crashes; the rigid body's energy residual
    stays below 0.2 % of the initial kinetic energy, the paper's does not
    vanish (its simplifications are not energy-consistent)."""
    v0 = 55 / 3.6
    out = {}
    for code in (1, 2):
        r = simulate_fmu(f"{fmus_dir}/CrashPlant.fmu", stop_time=3.0, output_interval=1e-3,
                         start_values={"v0": v0, "d0": 1.5 * v0, "scenario": 1, "formulation": code},
                         output=["max_yaw", "max_energy_residual", "energy_residual"])
        out[code] = (r["max_yaw"][-1], r["max_energy_residual"][-1])
    assert out[1][0] != pytest.approx(out[2][0], rel=0.05)
    assert out[2][1] < 2e-3
    assert out[1][1] > 10 * out[2][1]


def test_the_sweep_and_the_study_select_the_rigid_body_alike(study_bin: str, fmus_dir: str, engine_bin: str,
                                                              tmp_path: pathlib.Path) -> None:
    study, _ = run_master(study_bin, fmus_dir, tmp_path / "study", "--no-ssp", "--no-animations",
                          "--scenarios", "offset", "--cases", "free_rolling", "--speeds", "40",
                          "--set", "plant.formulation=2")
    out = tmp_path / "sweep.csv"
    subprocess.run([SWEEP, "--out", str(out),
                    "--fmus", fmus_dir, "--engine-bin", engine_bin, "--scenarios", "offset",
                    "--cases", "free_rolling", "--speeds", "40", "--grid", "CrashPlant.formulation=1,2",
                    "--workers", "1", "--no-progress"], check=True, capture_output=True)
    rows = {float(r["CrashPlant.formulation"]): r for r in csv.DictReader(open(out))}
    for m in METRICS:
        assert float(rows[2.0][m]) == pytest.approx(float(study[0][m]), rel=1e-12), m
    assert float(rows[1.0]["max_yaw_deg"]) != pytest.approx(float(rows[2.0]["max_yaw_deg"]), rel=0.05)
    # the study's own table carries the energy audit of every run
    assert float(study[0]["max_energy_residual_rel"]) < 2e-3
