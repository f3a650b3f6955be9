"""vdcs_crash.sweep (`vdcs-sweep`): points, parameter mapping, the local process pool, resume after an
interruption, the Rust and fmpy engines giving the same metrics, one engine process per worker,
a user's controller FMU, and the same points on a Dask LocalCluster giving the same metrics
exactly, the engine and FMUs sent from the client."""
import csv
import math
import os
import shutil
import signal
import subprocess
import sys

import pytest

from vdcs_crash import fmpy_master as fs
from vdcs_crash import rules as study_rules
from vdcs_crash import sweep as vs
from vdcs_crash.sweep import cli
from vdcs_crash.testing.checkout import ROOT, SWEEP


# Cheap but real points: the under-pitch case (all three FMUs) at the default rails and with
# stiffer rails, an offset ABS point with another tyre friction, and a point that must fail
# (the suspension rejects a negative gain when it is set).
POINTS = [
    {"scenario": "full", "case": "under_pitch", "speed_kmh": 55, "rail_scale": 1.0},
    {"scenario": "full", "case": "under_pitch", "speed_kmh": 55, "rail_scale": 1.3},
    {"scenario": "offset", "case": "abs", "speed_kmh": 40, "CrashPlant.mu_o": 0.9},
    {"scenario": "full", "case": "under_pitch", "speed_kmh": 55, "ActiveSuspension.target_pitch_gain": -1.0},
]


@pytest.fixture(scope="module")
def study(fmus_dir):
    s = fs.Study(fmus_dir)
    yield s
    s.close()


@pytest.fixture(scope="module")
def local(fmus_dir, engine_bin, tmp_path_factory):
    """POINTS on 2 local processes with the Rust engine (the default)."""
    out = str(tmp_path_factory.mktemp("local") / "sweep.csv")
    log = []
    rows = vs.run_sweep(POINTS, fmus_dir, out, workers=2, progress=False, log=log.append)
    return out, rows, log


@pytest.fixture(scope="module")
def local_fmpy(fmus_dir, tmp_path_factory):
    """POINTS on 2 local processes with the fmpy engine."""
    out = str(tmp_path_factory.mktemp("local_fmpy") / "sweep.csv")
    return vs.run_sweep(POINTS, fmus_dir, out, workers=2, progress=False, log=lambda s: None, engine="fmpy")


def same_metrics(a, b, rel=1e-9):
    """Every metric column of two rows agrees to `rel` (relative, absolute near 0)."""
    for c in vs.RESULT_COLUMNS:
        x, y = a[c], b[c]
        if isinstance(x, float) and isinstance(y, float):
            assert y == pytest.approx(x, rel=rel, abs=rel * 1e-3), (a["key"], c)
        else:
            assert x == y, (a["key"], c)


def test_grid_is_the_product_and_70_is_70_0():
    pts = vs.grid({"scenario": ["full", "offset"], "rail_scale": [0.8, 1, 1.25]}, base={"case": "abs"})
    assert len(pts) == 6
    assert pts[0] == {"scenario": "full", "case": "abs", "speed_kmh": 70.0, "rail_scale": 0.8}
    assert [p["rail_scale"] for p in pts[:3]] == [0.8, 1.0, 1.25]
    s = vs.run_settings()
    assert vs.point_key({"speed_kmh": 70}, s) == vs.point_key({"speed_kmh": 70.0, "case": "under_pitch"}, s)
    assert vs.point_key({"speed_kmh": 70}, s) != vs.point_key({"speed_kmh": 70.5}, s)
    assert vs.point_key({}, s) != vs.point_key({}, vs.run_settings(step=5e-4))


def test_latin_hypercube_fills_every_stratum_once():
    n = 17
    pts = vs.latin_hypercube({"CrashPlant.mu_o": (0.5, 1.0), "speed_kmh": (25, 85)}, n, seed=3)
    assert len(pts) == n
    for name, (lo, hi) in {"CrashPlant.mu_o": (0.5, 1.0), "speed_kmh": (25, 85)}.items():
        strata = sorted(int((p[name] - lo) / (hi - lo) * n) for p in pts)
        assert strata == list(range(n)), name
    assert pts == vs.latin_hypercube({"CrashPlant.mu_o": (0.5, 1.0), "speed_kmh": (25, 85)}, n, seed=3)
    assert pts != vs.latin_hypercube({"CrashPlant.mu_o": (0.5, 1.0), "speed_kmh": (25, 85)}, n, seed=4)


def test_conveniences_map_onto_the_fmus_parameters(study):
    plant = study.units[fs.PLANT].vars
    o = dict(vs.overrides(study, {"rail_scale": 1.5, "under_pitch_target_deg": 6.0, "CrashPlant.mu_o": 0.7}))
    ks = [n for n in plant if n.startswith(("rail_upper_k", "rail_lower_k"))]
    assert len(ks) >= 8
    for n in ks:
        assert o["plant." + n] == pytest.approx(1.5 * float(plant[n].start), rel=1e-15)
    assert not any(k.startswith("plant.rail_upper_d") for k in o)  # breakpoints stay
    assert o["suspension.target_pitch"] == pytest.approx(-math.radians(6.0))
    assert o["suspension.target_pitch_gain"] == 0.0
    # a fixed target: no speed schedule, no knee, no approach phase
    assert o["suspension.target_pitch_gain_high"] == 0.0
    assert o["suspension.approach_time_gain"] == 0.0
    # 6 deg is beyond the default most nose-up target (1.5 deg), so that floor moves with it.
    assert o["suspension.target_pitch_min"] == o["suspension.target_pitch"]
    assert "suspension.target_pitch_min" not in dict(vs.overrides(study, {"under_pitch_target_deg": 1.0}))
    assert o["plant.mu_o"] == 0.7
    # An explicit parameter wins over the convenience that also sets it.
    o = dict(vs.overrides(study, {"rail_scale": 2.0, "plant.rail_upper_k1": 5.0}))
    assert o["plant.rail_upper_k1"] == 5.0
    assert o["plant.rail_upper_k2"] == 2.0 * float(plant["rail_upper_k2"].start)


@pytest.mark.parametrize("name,why", [("CrashPlant.no_such", "no parameter"), ("CrashPlant.vehicle_speed",
                                      "no parameter"), ("CrashPlant.v0", "set by the study"),
                                      ("ActiveSuspension.mode", "set by the study"), ("Brakes.x", "Component"),
                                      ("mu_o", "Component")])
def test_bad_names_are_refused_before_anything_runs(study, fmus_dir, tmp_path, name, why):
    with pytest.raises(ValueError, match=why):
        vs.overrides(study, {name: 1.0})
    out = tmp_path / "s.csv"
    with pytest.raises(ValueError):
        vs.run_sweep([{name: 1.0}], fmus_dir, str(out), workers=1, progress=False)
    assert not out.exists()


def test_local_sweep_one_row_per_point_and_failures_recorded(local, study):
    out, rows, _ = local
    assert [r["key"] for r in rows] == [vs.point_key(p, vs.run_settings()) for p in POINTS]
    ok, failed = rows[:3], rows[3]
    assert all(r["error"] == "" for r in ok), [r["error"] for r in ok]
    # The engine's error names the refused value and why (the FMU's min, checked by the engine
    # before the point's first co-simulation).
    assert "EngineError" in failed["error"] and "target_pitch_gain=-1: -1 is below its min 0" in failed["error"]
    assert failed["max_pitch_deg"] is None
    # rail_scale 1 sets every rail stiffness to its start value: the plain study run (fmpy here).
    plain = fs.run(study, "full", "under_pitch", 55.0)
    same_metrics(plain, dict(rows[0], key="rail_scale 1"))
    # Stiffer rails: less crush, more deceleration.
    assert rows[1]["max_deformation_m"] < rows[0]["max_deformation_m"]
    assert rows[1]["max_deceleration_g"] > rows[0]["max_deceleration_g"]
    assert rows[2]["max_yaw_deg"] > 0.0 and rows[0]["max_yaw_deg"] == 0.0
    # The CSV is the same table, every digit kept (Parquet: the next test).
    header, back = vs.read_table(out)
    assert header[:6] == ["key", "scenario", "case", "speed_kmh", "rail_scale", "CrashPlant.mu_o"]
    assert back == rows


def test_the_parquet_beside_the_csv_is_the_same_table(local):
    import pyarrow.parquet as pq  # scripts/test-all.sh installs pyarrow: CI runs this test, never skips it
    out, rows, log = local
    path = out[:-4] + ".parquet"
    assert "and " + path in log[-1]
    header, _ = vs.read_table(out)
    t = pq.read_table(path)
    assert t.column_names == header
    back = t.to_pylist()
    assert len(back) == len(rows) == 4
    for a, b in zip(rows, back):
        for c in header:
            x, y = a[c], b[c]
            assert x == y or (x in (None, "") and y in (None, "")), (a["key"], c, x, y)
    # the failed point: its error kept, its metrics empty (null), not 0
    assert back[3]["error"] and back[3]["max_pitch_deg"] is None


def test_write_parquet_says_none_without_pyarrow(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "pyarrow", None)  # import pyarrow raises ImportError
    assert vs.write_parquet(str(tmp_path / "s.csv"), [{"key": "a"}], ["key"]) is None
    assert not (tmp_path / "s.parquet").exists()


def test_the_rust_and_fmpy_engines_give_the_same_metrics(local, local_fmpy):
    _, rows, _ = local
    assert [r["key"] for r in rows] == [r["key"] for r in local_fmpy]
    for a, b in zip(rows, local_fmpy):
        assert bool(a["error"]) == bool(b["error"]), (a["error"], b["error"])
        if not a["error"]:
            same_metrics(a, b)
    assert "FMICallException" in local_fmpy[3]["error"]
    assert {r["engine"] for r in local_fmpy} == {"fmpy"}
    assert local_fmpy[0]["fmus"] == rows[0]["fmus"]


def test_each_worker_process_keeps_one_engine_process(local):
    """No process start per point: every point of a worker process went to the same engine."""
    _, rows, _ = local
    engines = {}
    for r in rows:
        name, _, pid = r["engine"].partition(":")
        assert name == "rust" and int(pid) > 0, r["engine"]
        engines.setdefault(r["worker"], set()).add(pid)
    assert 1 <= len(engines) <= 2
    assert all(len(pids) == 1 for pids in engines.values()), engines


def test_an_engine_that_dies_fails_its_point_and_is_started_again(fmus_dir, engine_bin):
    """A crashing FMU kills the engine process, not the worker: that request fails with the
    engine's exit status, the next one starts a new engine."""
    engine = vs.make_engine("rust", fmus_dir)
    point = vs.normalise({"case": "free_rolling", "speed_kmh": 40})
    try:
        first = engine.pid
        os.kill(first, signal.SIGKILL)
        with pytest.raises(vs.EngineError, match="ended with status -9"):
            engine.solve(point, [], vs.run_settings())
        sol = engine.solve(point, [], vs.run_settings())
        assert engine.pid != first and sol["v0"] == pytest.approx(40 / 3.6, rel=1e-3)  # rolls freely
        with pytest.raises(vs.EngineError, match="has no variable"):
            engine.solve(point, [("plant.no_such", 1.0)], vs.run_settings())
        assert engine.solve(point, [], vs.run_settings()) == sol  # and it goes on after a refusal
    finally:
        engine.close()


def test_a_missing_engine_binary_is_refused_before_anything_runs(fmus_dir, tmp_path):
    out = tmp_path / "s.csv"
    with pytest.raises(ValueError, match="cargo build --release"):
        vs.run_sweep(POINTS[:1], fmus_dir, str(out), workers=1, progress=False,
                     binary=str(tmp_path / "no_such_study"))
    assert not out.exists()
    with pytest.raises(ValueError, match="engine"):
        vs.run_sweep(POINTS[:1], fmus_dir, str(out), workers=1, progress=False, engine="matlab")


def test_a_user_controller_in_place_of_the_abs(fmus_dir, engine_bin, tmp_path):
    """The third-party C brake of tests/fixtures through its mapping, in both engines."""
    from vdcs_crash.testing.fixtures import third_party_brake
    ctl = vs.Controller(third_party_brake(tmp_path, ROOT / "tests" / "fixtures"), "abs", str(ROOT / "examples" / "third_party_brake.map"))
    pts = [{"scenario": "full", "case": "abs", "speed_kmh": 55.0, "CrashPlant.mu_o": mu} for mu in (0.7, 0.9)]
    rust = vs.run_sweep(pts, fmus_dir, str(tmp_path / "r.csv"), workers=1, progress=False, controller=ctl,
                        log=lambda s: None)
    py = vs.run_sweep(pts, fmus_dir, str(tmp_path / "f.csv"), workers=2, progress=False, controller=ctl,
                      engine="fmpy", log=lambda s: None)
    ours = vs.bundle(fmus_dir)["digest"]
    for a, b in zip(rust, py):
        assert a["error"] == "" and b["error"] == "", (a["error"], b["error"])
        same_metrics(a, b)
        assert a["fmus"] == b["fmus"] != ours  # the controller and its mapping are part of the digest
        # The C brake's fixed torques slow the car before the impact: a higher initial speed.
        assert a["v0"] > 55.0 / 3.6 + 2.0
    assert rust[0]["max_deformation_m"] != rust[1]["max_deformation_m"]


def test_points_differing_only_in_the_rails_share_the_solve(local):
    _, rows, log = local
    assert "4 to run (3 initial-speed solves)" in log[0]
    # The same pre-impact motion, so the same initial conditions; the rails still act in the crash.
    assert (rows[0]["v0"], rows[0]["d0"]) == (rows[1]["v0"], rows[1]["d0"])
    assert rows[0]["solver_evaluations"] == rows[1]["solver_evaluations"] >= 1
    assert rows[0]["max_deformation_m"] != rows[1]["max_deformation_m"]


def test_a_finished_sweep_computes_nothing_again(local, fmus_dir, tmp_path):
    shared, rows, _ = local
    out = str(tmp_path / "sweep.csv")  # its own copy: the module's CSV stays as the sweep wrote it
    shutil.copyfile(shared, out)
    log = []
    again = vs.run_sweep(POINTS, fmus_dir, out, workers=2, progress=False, log=log.append)
    assert "4 already in" in log[0] and "0 to run" in log[0]
    assert again == rows  # the same rows, `seconds` and `worker` included: nothing reran
    log = []
    # The failing point runs in a worker process, never in pytest's: its FMU logs an error through
    # fmpy's default callbacks, whose native logger proxy is process-global and may point at a
    # callback another test (test_fmpy.py's Master) has since freed.
    vs.run_sweep(POINTS, fmus_dir, out, workers=2, progress=False, log=log.append, retry_failed=True)
    assert "3 already in" in log[0] and "1 to run" in log[0]
    assert len(vs.read_table(out)[1]) == 4  # the retried point replaced its row
    # A row computed with other FMU files does not count: that point runs again.
    header, table = vs.read_table(out)
    table[2]["fmus"] = "0" * 16
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in table:
            w.writerow([vs.table._cell(r[c]) for c in header])
    log = []
    again = vs.run_sweep(POINTS, fmus_dir, out, workers=1, progress=False, log=log.append)
    assert "1 rows of" in log[0] and "3 already in" in log[1] and "1 to run" in log[1]
    assert again[2]["fmus"] == again[0]["fmus"] != "0" * 16
    assert again[2]["max_yaw_deg"] == rows[2]["max_yaw_deg"]


def test_an_interrupted_sweep_resumes(fmus_dir, engine_bin, tmp_path):
    out = tmp_path / "s.csv"
    cmd = [SWEEP, "--fmus", fmus_dir, "--out", str(out), "--workers", "1", "--no-progress",
           "--cases", "free_rolling", "--speeds", "25,30,35,40"]
    # The sweep stops for good once 2 rows are on disk and says so (a deterministic point, no
    # polling race): it is killed there, its workers and engines with it (their own session).
    env = dict(os.environ, VDCS_SWEEP_PAUSE_AFTER_ROWS="2")
    p = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True, env=env, start_new_session=True)
    try:
        said = []
        for line in p.stderr:
            said.append(line)
            if "paused after 2 rows" in line:
                break
        assert p.poll() is None, "the sweep ended without pausing: %s" % "".join(said)
        os.killpg(p.pid, signal.SIGKILL)  # no chance to clean up
        p.wait()
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
        p.stderr.close()
    first = vs.read_table(str(out))[1]
    assert [x["speed_kmh"] for x in first] == [25.0, 30.0]
    # A torn last line, as a kill in the middle of a write leaves it, is dropped too.
    with open(out, "a") as f:
        f.write("deadbeef,full,free_rol")
    r = subprocess.run(cmd, stderr=subprocess.PIPE, text=True)
    assert r.returncode == 0, r.stderr
    assert "%d already in" % len(first) in r.stderr
    rows = vs.read_table(str(out))[1]
    assert [x["speed_kmh"] for x in rows] == [25.0, 30.0, 35.0, 40.0]
    assert rows[:len(first)] == first  # finished points kept, not recomputed
    assert all(x["error"] == "" and x["came_to_rest"] for x in rows)


def test_dask_local_cluster_gives_the_same_metrics(local, fmus_dir, tmp_path):
    import distributed  # scripts/test-all.sh installs it: CI runs this test, never skips it
    out, rows, _ = local
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        remote = vs.run_sweep(POINTS, fmus_dir, str(tmp_path / "d.csv"), scheduler=client, progress=False)

        def origin():
            workers = sys.modules["vdcs_crash.sweep.workers"]
            engines = [e.cmd[0] for e in workers._CACHE.engines.values()]
            return [workers.__file__, sys.modules["vdcs_crash.fmpy_master"].__file__] + engines

        files = client.run(origin)

        def rules_origin():
            m = sys.modules["vdcs_crash.rules"]
            return m.__file__, m._bundled() is not None, m.rules()

        rules = client.run(rules_origin)
    # The study's rules came to the workers inside the uploaded package (its zip): they have no
    # study binary of their own to ask.
    for path, beside, got in rules.values():
        assert not path.startswith(str(ROOT)) and beside, path
        assert got == study_rules.rules()
    # The workers ran the uploaded copies of the code and the scattered engine binary (their own
    # directories), not the repository's.
    engines = [x for paths in files.values() for x in paths[2:]]
    assert engines and all(os.path.basename(x) == "study" for x in engines)
    for path in (x for paths in files.values() for x in paths):
        assert not path.startswith(str(ROOT)), path
    assert {r["engine"].partition(":")[0] for r in remote} == {"rust"}
    assert [r["key"] for r in remote] == [r["key"] for r in rows]
    for a, b in zip(rows, remote):
        for c in vs.RESULT_COLUMNS:
            assert a[c] == b[c], (a["key"], c)
        assert bool(a["error"]) == bool(b["error"])
    assert remote[0]["fmus"] == rows[0]["fmus"]  # the scattered FMUs are the local ones
    assert remote[0]["worker"] != rows[0]["worker"]


def test_command_line_grid_and_lhs(fmus_dir, tmp_path, capsys):
    assert cli.main(["--dry-run", "--scenarios", "full,offset", "--grid", "rail_scale=0.8,1.2",
                    "--set", "CrashPlant.mu_o=0.9"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 4 and all('"CrashPlant.mu_o": 0.9' in x for x in lines)
    assert cli.main(["--dry-run", "--cases", "abs", "--lhs", "speed_kmh=25:85", "--lhs", "CrashPlant.mu_o=0.5:1",
                    "--samples", "5", "--scenarios", "full,offset"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 10
    # The failing point makes the command's status 1; its row is still written.
    out = tmp_path / "c.csv"
    assert cli.main(["--fmus", fmus_dir, "--out", str(out), "--workers", "2", "--no-progress", "--cases",
                    "under_pitch", "--grid", "ActiveSuspension.target_pitch_gain=-1"]) == 1
    with open(out) as f:
        (row,) = list(csv.DictReader(f))
    assert row["error"]


def test_the_old_script_path_is_the_console_script(tmp_path):
    """scripts/vdcs_sweep.py is a thin wrapper of `vdcs-sweep`: the same points for the same options."""
    args = ["--dry-run", "--scenarios", "full,offset", "--grid", "rail_scale=0.8,1.2"]
    old = subprocess.run([sys.executable, str(ROOT / "scripts" / "vdcs_sweep.py"), *args], capture_output=True,
                         text=True, check=True, cwd=str(tmp_path))
    new = subprocess.run([SWEEP, *args], capture_output=True, text=True, check=True, cwd=str(tmp_path))
    assert old.stdout == new.stdout and len(old.stdout.splitlines()) == 4
