"""The sweeps under hostile input (issue #23): an --out that is not our results table, or not a
regular file, is refused before any work and left as it was; two sweeps cannot share one --out;
bad axes and settings are refused with one line. Every refusal comes before a point runs, so
these tests are fast."""
import os
import subprocess
import sys

import pytest

from vdcs_crash import sweep as vs
from vdcs_crash.testing.checkout import SWEEP

ONE = ["--cases", "free_rolling", "--speeds", "70", "--workers", "1", "--no-progress"]


def sweep(fmus_dir, out, *args):
    """The sweep's command line in a subprocess: (return code, stderr)."""
    r = subprocess.run([SWEEP, "--fmus", fmus_dir, "--out", str(out), *ONE, *args],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)
    return r.returncode, r.stderr


@pytest.mark.parametrize("text", [b'{"my":"data"}', b"a,b\n1,2\n", b"key\n", b"\xff\xfe binary"])
def test_a_file_that_is_not_our_table_is_refused_and_kept(fmus_dir, tmp_path, text):
    out = tmp_path / "x.json"
    out.write_bytes(text)
    rc, err = sweep(fmus_dir, out)
    assert rc != 0
    assert "is not a results table of vdcs_sweep" in err, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert out.read_bytes() == text


def test_what_is_not_a_regular_file_is_refused(fmus_dir, tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    target = tmp_path / "real.csv"
    target.write_text("mine\n")
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    for out, says in [(fifo, "not a regular file"), (tmp_path, "not a regular file"),
                      (link, "a symbolic link"), ("/dev/null", "not a regular file")]:
        with pytest.raises(vs.TableError, match=says):
            vs.check_table_path(str(out))
    assert os.path.exists("/dev/null") and not os.path.isfile("/dev/null")
    assert target.read_text() == "mine\n"


def test_a_second_sweep_into_a_locked_table_is_refused(fmus_dir, tmp_path):
    out = tmp_path / "s.csv"
    cols = vs.columns([{"scenario": "full", "case": "free_rolling", "speed_kmh": 70.0}])
    # another process holds the table, as a running sweep does
    holder = subprocess.Popen(
        [sys.executable, "-c",
         "import sys; from vdcs_crash import sweep as vs; t = vs.Table(%r, %r); "
         "t.append({'key': 'k1', 'scenario': 'full'}); print('locked', flush=True); sys.stdin.read()"
         % (str(out), cols)],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        before = out.read_bytes()
        rc, err = sweep(fmus_dir, out)
        assert rc != 0
        assert "is being written by another sweep" in err, err
        assert len(err.strip().splitlines()) == 1, err
        assert out.read_bytes() == before
        with pytest.raises(vs.TableError, match="another sweep"):
            vs.Table(str(out), cols)
    finally:
        holder.stdin.close()
        holder.wait(timeout=60)
    # once it has ended, the table is free again and its row kept
    t = vs.Table(str(out), cols)
    assert [r["key"] for r in t.rows] == ["k1"]
    t.close()


def test_our_table_with_a_torn_last_line_resumes(tmp_path):
    out = tmp_path / "s.csv"
    cols = vs.columns([{"scenario": "full"}])
    t = vs.Table(str(out), cols)
    t.append({"key": "a", "scenario": "full"})
    t.close()
    with open(out, "a") as f:
        f.write("b,fu")
    t = vs.Table(str(out), cols)
    assert [r["key"] for r in t.rows] == ["a"]
    t.append({"key": "c", "scenario": "full"})
    rows = t.finish(["a", "c"])
    t.close()
    assert [r["key"] for r in rows] == ["a", "c"]
    assert [p.name for p in tmp_path.iterdir()] == ["s.csv"], "no temporary file left"


@pytest.mark.parametrize("args, says", [
    (["--step", "1e-12"], "--step 1e-12: the communication step must be within"),
    (["--step", "10"], "--step 10.0: the communication step must be within"),
    (["--t-end", "inf"], "--t-end inf: the run must end after the impact"),
    (["--t-end", "1"], "--t-end 1.0: the run must end after the impact"),
    (["--t-max", "1e9"], "--t-max 1000000000.0"),
    (["--point-timeout", "0"], "--point-timeout 0.0"),
])
def test_settings_no_point_can_finish_with_are_refused(fmus_dir, tmp_path, args, says):
    out = tmp_path / "s.csv"
    rc, err = sweep(fmus_dir, out, *args)
    assert rc != 0 and says in err, err
    assert len(err.strip().splitlines()) == 1, err
    assert not out.exists()


@pytest.mark.parametrize("engine", ["rust", "fmpy"])
def test_a_point_past_its_wall_time_limit_is_stopped_and_its_row_says_so(fmus_dir, engine_bin, tmp_path,
                                                                         engine):
    # a limit already over at the first communication point: deterministic on any machine
    out = tmp_path / "s.csv"
    rows = vs.run_sweep([{"case": "free_rolling", "speed_kmh": 70}], fmus_dir, str(out), workers=1,
                        progress=False, log=lambda s: None, engine=engine,
                        settings=vs.run_settings(wall_s=1e-9))
    assert len(rows) == 1 and "wall-time limit of 1e-09 s reached" in rows[0]["error"].replace("1e-9 s", "1e-09 s"), rows[0]["error"]
    assert vs.read_table(str(out))[1][0]["error"] == rows[0]["error"]


def test_an_engine_that_never_answers_is_stopped(fmus_dir, tmp_path, monkeypatch):
    # an engine stuck inside a step: it said it was ready, then nothing
    fake = tmp_path / "stuck-engine"
    fake.write_text("#!%s\nimport json, sys\nprint(json.dumps({'ok': True, 'ready': True, 'pid': 1}), "
                    "flush=True)\nsys.stdin.read()\n" % sys.executable)
    fake.chmod(0o755)
    monkeypatch.setattr(vs.engines, "ENGINE_GRACE", 0.0)
    rows = vs.run_sweep([{"case": "free_rolling", "speed_kmh": 70}], fmus_dir, str(tmp_path / "s.csv"),
                        workers=1, progress=False, log=lambda s: None, binary=str(fake),
                        settings=vs.run_settings(wall_s=0.5))
    vs.run._close_kept()
    assert "no answer within 0.5 s" in rows[0]["error"] and "engine was stopped" in rows[0]["error"], rows


@pytest.mark.parametrize("args, says", [
    (["--set", "scenario=moon"], "--set scenario=moon: scenario is an axis of the sweep; give it with --scenarios"),
    (["--scenarios", "moon"], "scenario 'moon': one of"),
    (["--set", "CrashPlant.mu_o=nan"], "not a finite number"),
    (["--speeds", ""], "--speeds '': no values"),
    (["--speeds", "70,70"], "70 given twice"),
    (["--speeds", "abc"], "--speeds: 'abc' is not a number"),
    (["--lhs", "CrashPlant.mu_o=0.5:1", "--samples", "0"], "--samples 0: at least 1"),
    (["--grid", "rail_scale=1,1.0"], "given twice"),
    (["--set", "AbsController.slip_hi=0.2"], "'AbsController.slip_hi': abs has no parameter 'slip_hi'"),
])
def test_misleading_or_empty_sweeps_are_one_clear_line(fmus_dir, tmp_path, args, says):
    out = tmp_path / "s.csv"
    rc, err = sweep(fmus_dir, out, *args)
    assert rc != 0 and says in err, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert not out.exists()


@pytest.mark.parametrize("engine, workers", [("fmpy", "1"), ("rust", "2")])
def test_a_terminated_sweep_leaves_no_unpacked_fmus(fmus_dir, engine_bin, tmp_path, engine, workers):
    import signal
    import time
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    (tmp / "vdcs_fmpy_999999999_stale").mkdir()  # a killed process's: removed by the next
    out = tmp_path / "s.csv"
    env = dict(os.environ, TMPDIR=str(tmp))
    p = subprocess.Popen([SWEEP, "--fmus", fmus_dir, "--out", str(out), "--no-progress",
                          "--engine", engine, "--workers", workers, "--cases", "free_rolling",
                          "--speeds", ",".join(str(v) for v in range(25, 86))],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        for _ in range(3000):  # until the first row is in (bounded)
            if p.poll() is not None or (out.exists() and len(out.read_text().splitlines()) >= 2):
                break
            time.sleep(0.1)
        assert p.poll() is None, p.communicate()
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 130, err
    assert "Traceback" not in err, err
    assert sorted(os.listdir(tmp)) == [], "left in the temp dir"
    assert len(vs.read_table(str(out))[1]) >= 1  # the rows done are kept


def test_a_users_parquet_file_beside_the_table_is_refused_and_kept(fmus_dir, tmp_path):
    pytest.importorskip("pyarrow")
    mine = tmp_path / "s.parquet"
    mine.write_bytes(b"PAR1 my own data")
    rc, err = sweep(fmus_dir, tmp_path / "s.csv")
    assert rc != 0 and "is not the Parquet copy of a results table" in err, err
    assert len(err.strip().splitlines()) == 1, err
    assert mine.read_bytes() == b"PAR1 my own data"
    assert not (tmp_path / "s.csv").exists()


def test_a_broken_fmu_folder_is_one_line(tmp_path):
    import shutil
    fmus = tmp_path / "fmus"
    fmus.mkdir()
    for name in ("CrashPlant.fmu", "AbsController.fmu", "ActiveSuspension.fmu"):
        (fmus / name).write_bytes(b"not a zip")
    rc, err = sweep(str(fmus), tmp_path / "s.csv", "--engine", "fmpy")
    assert rc != 0 and "not a readable FMU" in err, err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    shutil.rmtree(fmus)
