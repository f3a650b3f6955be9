"""optimize and the sweeps' Python errors under hostile input (issues #22 finding 9, #23 item 10):
a --storage that is not an Optuna study store is refused and left as it was; a missing optuna or
matplotlib, and a pythonfmu controller without the preload, are one line before any work; Ctrl-C
ends optimize with status 130 and no traceback."""
from __future__ import annotations

import os
import pathlib
import signal
import sqlite3
import subprocess
import time


from vdcs_crash.testing.checkout import SWEEP

PROBLEM = ["--cases", "free_rolling", "--speeds", "70", "--param", "CrashPlant.mu_o=0.6:1.0",
           "--objective", "max_pitch_deg", "--workers", "1", "--no-progress"]


def optimize(fmus_dir: str, tmp: pathlib.Path, *args: str, env: dict | None = None,
             ) -> subprocess.CompletedProcess:
    return subprocess.run([SWEEP, "optimize", "--fmus", fmus_dir, "--out", str(tmp / "o.csv"),
                           *PROBLEM, *args], capture_output=True, text=True, timeout=300, env=env)


def one_line(r: subprocess.CompletedProcess, says: str) -> None:
    assert r.returncode != 0, r.stdout + r.stderr
    assert says in r.stderr, r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_a_corrupt_or_foreign_storage_is_refused_and_left_alone(fmus_dir, tmp_path):
    corrupt = tmp_path / "corrupt.db"
    corrupt.write_bytes(b"SQLite format 3\x00" + b"\x07" * 4000)
    one_line(optimize(fmus_dir, tmp_path, "--storage", str(corrupt)), "is not a readable SQLite database")
    assert corrupt.read_bytes() == b"SQLite format 3\x00" + b"\x07" * 4000
    text = tmp_path / "notes.db"
    text.write_text("my notes\n")
    one_line(optimize(fmus_dir, tmp_path, "--storage", str(text)), "is not a SQLite database")
    user = tmp_path / "userdata.db"
    con = sqlite3.connect(user)
    con.execute("CREATE TABLE customers (name TEXT)")
    con.execute("INSERT INTO customers VALUES ('Ada')")
    con.commit()
    con.close()
    before = user.read_bytes()
    one_line(optimize(fmus_dir, tmp_path, "--storage", str(user)), "not an Optuna study store")
    assert user.read_bytes() == before
    assert not (tmp_path / "o.csv").exists()


def _without(tmp: pathlib.Path, module: str) -> dict:
    """An environment in which `import module` fails, as on a machine without it."""
    shadow = tmp / ("no-" + module)
    shadow.mkdir()
    (shadow / (module + ".py")).write_text("raise ImportError('no module named %s')\n" % module)
    return dict(os.environ, PYTHONPATH=str(shadow) + os.pathsep + os.environ.get("PYTHONPATH", ""))


def test_a_missing_optuna_or_matplotlib_is_one_line_before_any_work(fmus_dir, tmp_path):
    r = optimize(fmus_dir, tmp_path, "--storage", str(tmp_path / "a.db"), env=_without(tmp_path, "optuna"))
    one_line(r, "optimize needs the [optimize] extra: pip install vdcs-crash[optimize]")
    r = optimize(fmus_dir, tmp_path, "--storage", str(tmp_path / "b.db"), "--plot", str(tmp_path / "p.png"),
                 env=_without(tmp_path, "matplotlib"))
    one_line(r, "optimize --plot needs the [plot] extra: pip install vdcs-crash[plot]")
    assert not (tmp_path / "b.db").exists() and not (tmp_path / "o.csv").exists()


def test_ctrl_c_ends_optimize_with_130_and_no_traceback(fmus_dir, tmp_path):
    storage = tmp_path / "c.db"
    p = subprocess.Popen([SWEEP, "optimize", "--fmus", fmus_dir, "--out", str(tmp_path / "o.csv"),
                          "--storage", str(storage), "--trials", "100000", *PROBLEM],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # wait for the first point's row: the run is then inside its trials (bounded wait)
        for _ in range(3000):
            if (tmp_path / "o.csv").exists() and len((tmp_path / "o.csv").read_text().splitlines()) >= 2:
                break
            if p.poll() is not None:
                break
            time.sleep(0.1)
        assert p.poll() is None, p.communicate()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 130, err
    assert "Traceback" not in err and "interrupted" in err, err


def test_a_pythonfmu_controller_without_the_preload_is_one_line(fmus_dir, engine_bin, tmp_path):
    from vdcs_crash.testing.fixtures import pythonfmu_brake
    fmu = pythonfmu_brake(tmp_path)
    env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    r = subprocess.run([SWEEP, "--fmus", fmus_dir, "--out", str(tmp_path / "s.csv"),
                        "--cases", "abs", "--speeds", "55", "--workers", "2", "--no-progress",
                        "--controller-fmu", str(fmu), "--replaces", "abs"],
                       capture_output=True, text=True, timeout=300, env=env)
    one_line(r, "is a pythonfmu FMU")
    assert "LD_PRELOAD" in r.stderr and "--engine fmpy" in r.stderr
    assert not (tmp_path / "s.csv").exists()
