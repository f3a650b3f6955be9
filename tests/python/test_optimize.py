"""vdcs_crash.optimize (`vdcs-sweep optimize`, `vdcs-optimize`): expressions are checked before anything
runs, a few Optuna trials with the Rust engine improve on the first one (a level under-pitch
target) within the deformation constraint, and a second run resumes the storage without
computing a point twice; a trial a killed run left running is queued again."""
import json
import subprocess

import pytest

from vdcs_crash import optimize as vo
from vdcs_crash import sweep as vs
from vdcs_crash.testing.checkout import SWEEP



def test_expressions_know_the_metrics_and_nothing_else():
    names = vo.NUMERIC + ["speed_kmh", "free_rolling_max_deformation_m"]
    e = vo.Expression("max_pitch_deg + 0.1 * max(max_yaw_deg, 1)", names)
    assert e({"max_pitch_deg": 2.0, "max_yaw_deg": 30.0}) == pytest.approx(5.0)
    for bad, why in [("max_pitch", "unknown name"), ("__import__('os')", "unknown name"),
                     ("max_pitch_deg.real", "only names"), ("max_pitch_deg +", "expression")]:
        with pytest.raises(ValueError, match=why):
            vo.Expression(bad, names)
    with pytest.raises(ValueError, match="LOW < HIGH"):
        vo.parse_param("under_pitch_target_deg=3:1")
    assert vo.parse_param("ActiveSuspension.force_max=1000:9000:log") == ("ActiveSuspension.force_max", 1000.0,
                                                                           9000.0, True)


def test_the_score_aggregates_points_and_needs_every_point(fmus_dir):
    p = vo.Problem(["full", "offset"], ["under_pitch"], [70], [("under_pitch_target_deg", 0, 5, False)],
                   "max_pitch_deg + max_yaw_deg", ["max_deformation_m - free_rolling_max_deformation_m"], "max")
    assert len(p.points({"under_pitch_target_deg": 1.0})) == 2 and len(p.baseline_points()) == 2
    row = {c: 1.0 for c in vo.NUMERIC}
    rows = [dict(row, scenario="full", speed_kmh=70.0, error="", max_pitch_deg=3.0),
            dict(row, scenario="offset", speed_kmh=70.0, error="", max_deformation_m=2.0)]
    base = {("full", 70.0): dict(row, error=""), ("offset", 70.0): dict(row, error="", max_deformation_m=1.5)}
    value, cons, error = p.score(rows, base)
    assert (value, cons, error) == (4.0, [0.5], "")
    rows[1]["error"] = "EngineError: refused"
    assert p.score(rows, base)[2].startswith("1 of 2 points failed")


def optimize(tmp_path, trials, fmus_dir):
    cmd = [SWEEP, "optimize", "--fmus", fmus_dir, "--storage", str(tmp_path / "o.db"),
           "--scenarios", "full", "--cases", "under_pitch", "--speeds", "70",
           "--param", "under_pitch_target_deg=0:5", "--start", "under_pitch_target_deg=0",
           "--objective", "max_pitch_deg", "--constraint", "max_deformation_m - free_rolling_max_deformation_m",
           "--trials", str(trials), "--workers", "1", "--seed", "3", "--no-progress",
           "--best-json", str(tmp_path / "best.json")]
    return subprocess.run(cmd, capture_output=True, text=True)


def test_a_few_trials_improve_on_the_first_and_resume(fmus_dir, engine_bin, tmp_path):
    import optuna  # scripts/test-all.sh installs it: CI runs this test, never skips it
    r = optimize(tmp_path, 4, fmus_dir)
    assert r.returncode == 0, r.stderr
    best = json.loads((tmp_path / "best.json").read_text())
    study = optuna.load_study(study_name="vdcs", storage="sqlite:///" + str(tmp_path / "o.db"))
    trials = vo.complete(study)
    assert len(trials) == 4
    first = trials[0]
    assert first.params == {"under_pitch_target_deg": 0.0}
    # A level target leaves the car free to pitch; any nose-up target found does better.
    assert best["objective"] < first.value - 1.0
    assert best["constraints"][0] <= 0.0
    assert any("--set suspension.target_pitch=" in f for f in best["study_flags"])
    _, rows = vs.read_table(str(tmp_path / "o.csv"))
    assert len(rows) == 5  # 4 trials, 1 free-rolling baseline
    r = optimize(tmp_path, 6, fmus_dir)
    assert r.returncode == 0, r.stderr
    study = optuna.load_study(study_name="vdcs", storage="sqlite:///" + str(tmp_path / "o.db"))
    assert len(vo.complete(study)) == 6
    _, again = vs.read_table(str(tmp_path / "o.csv"))
    assert len(again) == 7
    # The rows of the first run were not computed again (the same timings, the same worker).
    old = {x["key"]: x for x in rows}
    assert all(old[x["key"]] == x for x in again if x["key"] in old)


def test_a_trial_left_running_is_queued_again(tmp_path):
    import optuna
    storage = str(tmp_path / "k.db")
    study = vo.open_study(storage, "k", seed=0)
    t = study.ask({"x": optuna.distributions.FloatDistribution(0.0, 1.0)})
    x = t.params["x"]  # the process is killed here: the trial stays RUNNING
    study = vo.open_study(storage, "k", seed=0)
    states = [s.state for s in study.trials]
    assert states[0] == optuna.trial.TrialState.FAIL
    assert states[1] == optuna.trial.TrialState.WAITING
    again = study.ask({"x": optuna.distributions.FloatDistribution(0.0, 1.0)})
    assert again.params["x"] == x
