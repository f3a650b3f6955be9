"""vdcs_crash.sweep on Dask beyond a LocalCluster handed in by a test (issue #28, gap 4):
`--scheduler ADDRESS` on the command line, to a scheduler and a worker started as separate
processes on localhost (the `dask scheduler` and `dask worker` programs); `--local-cluster N` on
the command line; a user's controller FMU on Dask; the fmpy engine on Dask. Each against the same
points run in local processes."""
import subprocess
import sys

import pytest

from vdcs_crash import sweep as vs
from vdcs_crash.testing.checkout import ROOT, SWEEP

ARGS = ["--cases", "abs,under_pitch", "--speeds", "40", "--grid", "CrashPlant.mu_o=0.8,0.9", "--no-progress"]


def metrics_equal(a, b, rel=0.0):
    assert [r["key"] for r in a] == [r["key"] for r in b]
    for x, y in zip(a, b):
        assert x["error"] == "" and y["error"] == "", (x["error"], y["error"])
        for c in vs.RESULT_COLUMNS:
            if rel and isinstance(x[c], float):
                assert y[c] == pytest.approx(x[c], rel=rel, abs=rel * 1e-3), (x["key"], c)
            else:
                assert x[c] == y[c], (x["key"], c)


def sweep_cli(fmus_dir, out, *args, points=ARGS):
    """The sweep as a command, in a process of its own: a LocalCluster of an earlier test in this
    process leaves pytest's vdcs_crash package reloaded from that cluster's (deleted) upload,
    so Dask sweeps from this process are not independent of the tests before them."""
    r = subprocess.run([SWEEP, "--fmus", fmus_dir, "--out", str(out), *points, *args],
                       capture_output=True, text=True, cwd=str(out.parent))
    assert r.returncode == 0, r.stderr
    return r, vs.read_table(str(out))[1]


@pytest.fixture(scope="module")
def local_rows(fmus_dir, engine_bin, tmp_path_factory):
    """ARGS on local processes with the Rust engine."""
    _, rows = sweep_cli(fmus_dir, tmp_path_factory.mktemp("local") / "s.csv", "--workers", "2")
    assert len(rows) == 4
    return rows


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """A Dask scheduler and one worker, each a process of its own on localhost, started in a
    folder outside the repository; yields the scheduler's address."""
    home = tmp_path_factory.mktemp("dask")
    procs = []

    def start(*cmd):
        p = subprocess.Popen([sys.executable, "-m", *cmd], cwd=str(home), stderr=subprocess.PIPE, text=True)
        procs.append(p)
        return p

    try:
        sched = start("distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
                      "--no-dashboard")
        address = None
        for line in sched.stderr:  # the scheduler says where it listens, then goes on logging
            if "Scheduler at:" in line:
                address = line.split("Scheduler at:", 1)[1].strip()
                break
        assert address and address.startswith("tcp://127.0.0.1:"), address
        # the rest of its log is not read: a thread drains it so that the pipe never fills
        import threading
        threading.Thread(target=lambda: [None for _ in sched.stderr], daemon=True).start()
        worker = start("distributed.cli.dask_worker", address, "--nworkers", "1", "--nthreads", "1",
                       "--no-dashboard", "--local-directory", str(home))
        threading.Thread(target=lambda: [None for _ in worker.stderr], daemon=True).start()
        from distributed import Client
        with Client(address, timeout="60s") as c:
            c.wait_for_workers(1, timeout=120)  # a bounded wait on the condition, not a sleep
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=60)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_the_command_line_runs_on_a_scheduler_given_by_its_address(cluster, local_rows, fmus_dir, tmp_path):
    r, rows = sweep_cli(fmus_dir, tmp_path / "s.csv", "--scheduler", cluster)
    assert "on Dask cluster %s" % cluster in r.stderr
    metrics_equal(local_rows, rows)
    assert {x["engine"].partition(":")[0] for x in rows} == {"rust"}
    # the worker is not this process nor one of its children: another host's name or pid
    assert all(x["worker"] != local_rows[0]["worker"] for x in rows)


def test_the_command_line_starts_a_local_cluster(local_rows, fmus_dir, tmp_path):
    r, rows = sweep_cli(fmus_dir, tmp_path / "s.csv", "--local-cluster", "2")
    assert "on Dask cluster tcp://" in r.stderr
    metrics_equal(local_rows, rows)


def test_the_fmpy_engine_on_dask_gives_the_rust_metrics(cluster, local_rows, fmus_dir, tmp_path):
    _, rows = sweep_cli(fmus_dir, tmp_path / "s.csv", "--scheduler", cluster, "--engine", "fmpy")
    assert {x["engine"] for x in rows} == {"fmpy"}
    metrics_equal(local_rows, rows, rel=1e-9)


def test_a_user_controller_on_dask(cluster, fmus_dir, engine_bin, tmp_path):
    """The third-party C brake (tests/fixtures) in place of the ABS: its FMU and mapping are sent
    to the worker with ours, and the results are the local processes', with either engine."""
    from vdcs_crash.testing.fixtures import third_party_brake
    ctl = ["--controller-fmu", third_party_brake(tmp_path, ROOT / "tests" / "fixtures"), "--mapping", str(ROOT / "examples" / "third_party_brake.map")]
    pts = ["--cases", "abs", "--speeds", "55", "--grid", "CrashPlant.mu_o=0.7,0.9", "--no-progress"]
    _, local = sweep_cli(fmus_dir, tmp_path / "l.csv", "--workers", "1", *ctl, points=pts)
    assert local[0]["v0"] > 55.0 / 3.6 + 2.0  # the C brake's fixed torques, not our ABS
    assert local[0]["fmus"] != vs.bundle(fmus_dir)["digest"]  # the controller is part of the digest
    for engine in ("rust", "fmpy"):
        r, remote = sweep_cli(fmus_dir, tmp_path / (engine + ".csv"), "--scheduler", cluster, "--engine", engine,
                              *ctl, points=pts)
        assert "on Dask cluster %s" % cluster in r.stderr
        metrics_equal(local, remote, rel=1e-9 if engine == "fmpy" else 0.0)
        assert remote[0]["fmus"] == local[0]["fmus"]


def test_fmi3_on_dask_gives_the_fmi2_metrics_bit_for_bit(cluster, local_rows, fmus_dir, tmp_path):
    """`--fmi 3` on a cluster: the FMI 3.0 FMUs are what the worker gets (their digest), it runs
    them through FMI 3.0 on either engine, and the metrics are the FMI 2.0 local ones exactly."""
    fmus3 = fmus_dir + "/fmi3"
    for engine in ("rust", "fmpy"):
        r, rows = sweep_cli(fmus3, tmp_path / (engine + ".csv"), "--fmi", "3", "--scheduler", cluster,
                            "--engine", engine)
        assert "%s engine, FMI 3.0" % engine in r.stderr
        metrics_equal(local_rows, rows)
        assert {x["fmus"] for x in rows} == {vs.bundle(fmus3)["digest"]}
