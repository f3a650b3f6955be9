"""The sweeps through FMI 3.0 (issue #25): `vdcs-sweep --fmi 3`, `run_sweep(..., fmi=3)` and
`run_case(..., fmi=3)` run the FMI 3.0 FMUs (fmus/fmi3/, the same models packed by the same
library) -- the Rust engine as `study --batch --fmi 3`, the fmpy engine through FMU3Slave -- and
give the FMI 2.0 sweep's table bit for bit, but for the columns that say where, when and with
which files a point ran. A bad or contradictory --fmi is refused with one line before any work."""
import csv
import os
import subprocess

import pytest

import vdcs_crash as vc
from vdcs_crash import sweep as vs
from vdcs_crash.testing.checkout import FMPY_STUDY, ROOT, SWEEP

# A few cheap but real points: all three FMUs (two sharing one initial-speed solve), another
# scenario and friction with the ABS only, and a point the suspension refuses (its error row).
POINTS = [
    {"scenario": "full", "case": "under_pitch", "speed_kmh": 55, "rail_scale": 1.0},
    {"scenario": "full", "case": "under_pitch", "speed_kmh": 55, "rail_scale": 1.3},
    {"scenario": "offset", "case": "abs", "speed_kmh": 40, "CrashPlant.mu_o": 0.9},
    {"scenario": "full", "case": "under_pitch", "speed_kmh": 55, "ActiveSuspension.target_pitch_gain": -1.0},
]
# What differs between two runs of the same points: wall and CPU times, the host and process,
# and the digest of the FMU files (other files: the FMI 3.0 FMUs).
WHERE = {"seconds", "cpu_seconds", "solve_seconds", "worker", "engine", "fmus"}


def table(path, error_text=True):
    """A results table as written: its header and rows as lists of the CSV's strings, without
    WHERE; with `error_text` False an error cell says only that the point failed (the fmpy
    engine's error names the FMI call, fmi2SetReal or fmi3SetFloat64; the Rust engine's is the
    same text through both versions)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    keep = [i for i, c in enumerate(rows[0]) if c not in WHERE]
    error = rows[0].index("error")
    out = [[r[i] for i in keep] for r in rows]
    if not error_text:
        for r, full in zip(out[1:], rows[1:]):
            r[keep.index(error)] = "failed" if full[error] else ""
    return out


def sweep(fmus, out, engine, fmi, workers, error_text=True):
    vs.run_sweep(POINTS, fmus, str(out), workers=workers, progress=False, log=lambda s: None, engine=engine,
                 fmi=fmi)
    return table(out, error_text)


@pytest.fixture(scope="module")
def fmi2_table(fmus_dir, engine_bin, tmp_path_factory):
    """POINTS through FMI 2.0 on the Rust engine, 2 local processes."""
    out = tmp_path_factory.mktemp("fmi2") / "s.csv"
    sweep(fmus_dir, out, "rust", 2, 2)
    assert len(table(out)) == 1 + len(POINTS)
    errors = table(out)[0].index("error")
    assert [r[errors] for r in table(out, False)[1:]] == ["", "", "", "failed"]  # the refused gain
    assert "below its min" in table(out)[-1][errors]
    return out


@pytest.mark.parametrize("engine,workers", [("rust", 2), ("rust", 1), ("fmpy", 1)])
def test_fmi3_sweep_is_the_fmi2_sweep_bit_for_bit(fmi2_table, fmus_dir, fmus3_dir, engine, workers, tmp_path):
    """Both engines, in this process and in a process pool: the same CSV cells (floats are
    written as repr, so equal text is equal bits); the two engines agree bit for bit, too."""
    out = tmp_path / "s.csv"
    text = engine == "rust"
    assert sweep(fmus3_dir, out, engine, 3, workers, text) == table(fmi2_table, text)
    header, rows = vs.read_table(str(out))
    assert {r["fmus"] for r in rows} == {vs.bundle(fmus3_dir)["digest"]} != {vs.bundle(fmus_dir)["digest"]}
    assert {r["engine"].partition(":")[0] for r in rows} == {engine}


def test_the_fmpy_engine_through_fmi2_is_the_fmi3_one(fmi2_table, fmus_dir, fmus3_dir, tmp_path):
    """The fmpy engine's own FMI 2.0 sweep (FMU2Slave) closes the square: both versions, both
    engines, one table."""
    fmi3 = tmp_path / "fmi3.csv"
    assert sweep(fmus_dir, tmp_path / "s.csv", "fmpy", 2, 1, False) == table(fmi2_table, False)
    # the fmpy engine's error: the same reason through either version, but for the call's name
    sweep(fmus3_dir, fmi3, "fmpy", 3, 1)
    e2, e3 = (table(p)[-1][table(p)[0].index("error")] for p in (tmp_path / "s.csv", fmi3))
    assert "fmi2SetReal failed with status 3" in e2 and e3 == e2.replace("fmi2SetReal", "fmi3SetFloat64")


def test_the_command_line_sweeps_through_fmi3(fmus_dir, engine_bin, tmp_path):
    """`vdcs-sweep --fmi 3` against `vdcs-sweep` (FMI 2.0): the FMI 3.0 one without --fmus finds
    the fmi3/ subfolder of $VDCS_FMUS, where `package` writes them; its log says the version."""
    args = ["--scenarios", "full", "--cases", "under_pitch", "--speeds", "55", "--grid", "rail_scale=1.0,1.3",
            "--workers", "1", "--no-progress"]
    env = dict(os.environ, VDCS_FMUS=fmus_dir)
    r2 = subprocess.run([SWEEP, "--fmus", fmus_dir, "--out", str(tmp_path / "2.csv"), *args],
                        capture_output=True, text=True, timeout=600)
    r3 = subprocess.run([SWEEP, "--fmi", "3", "--out", str(tmp_path / "3.csv"), *args],
                        capture_output=True, text=True, timeout=600, env=env)
    assert r2.returncode == 0 and r3.returncode == 0, r2.stderr + r3.stderr
    assert "rust engine, FMI 2.0" in r2.stderr and "rust engine, FMI 3.0" in r3.stderr
    assert table(tmp_path / "3.csv") == table(tmp_path / "2.csv")
    assert vs.read_table(str(tmp_path / "3.csv"))[1][0]["fmus"] == vs.bundle(os.path.join(fmus_dir, "fmi3"))["digest"]


def test_run_case_through_fmi3_is_the_fmi2_row(fmus_dir, fmus3_dir, engine_bin):
    """The notebook API's one run, both engines: the FMI 3.0 row is the FMI 2.0 row."""
    for engine in ("rust", "fmpy"):
        rows = [vc.run_case("offset", "abs", 40.0, {"CrashPlant.mu_o": 0.9}, fmus=d, engine=engine, fmi=v)
                for d, v in ((fmus_dir, 2), (fmus3_dir, 3))]
        assert [{k: v for k, v in r.items() if k not in WHERE} for r in rows[1:]] == \
            [{k: v for k, v in rows[0].items() if k not in WHERE}], engine


def test_a_user_fmi2_controller_couples_with_our_fmi3_fmus(fmus_dir, fmus3_dir, engine_bin, tmp_path):
    """A user's FMI 2.0 controller (the third-party C brake) in place of our ABS beside our
    FMI 3.0 plant: two FMI versions in one co-simulation, the FMI 2.0 sweep's results."""
    from vdcs_crash.testing.fixtures import third_party_brake
    ctl = vs.Controller(third_party_brake(tmp_path, ROOT / "tests" / "fixtures"), "abs",
                        str(ROOT / "examples" / "third_party_brake.map"))
    pts = vs.grid({"case": ["abs"], "speed_kmh": [55], "CrashPlant.mu_o": [0.7, 0.9]})
    tables = []
    for engine in ("rust", "fmpy"):
        for d, v in ((fmus_dir, 2), (fmus3_dir, 3)):
            out = tmp_path / ("%s%d.csv" % (engine, v))
            vs.run_sweep(pts, d, str(out), workers=1, progress=False, log=lambda s: None, engine=engine,
                         controller=ctl, fmi=v)
            tables.append(table(out))
    assert all(t == tables[0] for t in tables[1:])
    header, rows = tables[0][0], tables[0][1:]
    assert all(r[header.index("error")] == "" for r in rows)
    assert float(rows[0][header.index("v0")]) > 55.0 / 3.6 + 2.0  # the C brake's fixed torques, not our ABS


def refused(fmus, out, *args):
    """`vdcs-sweep` with `args`: (return code, stderr); it must not have written `out`."""
    r = subprocess.run([SWEEP, "--fmus", fmus, "--out", str(out), "--cases", "abs", "--speeds", "55",
                        "--workers", "1", "--no-progress", *args], capture_output=True, text=True, timeout=120)
    assert not os.path.exists(out), "a refused sweep wrote its table"
    return r.returncode, r.stderr


@pytest.mark.parametrize("value", ["4", "1", "3.1", "two", ""])
def test_a_bad_fmi_is_refused_in_one_line(fmus_dir, tmp_path, value):
    rc, err = refused(fmus_dir, tmp_path / "s.csv", "--fmi", value)
    assert rc != 0
    assert err.strip().splitlines() == ["vdcs-sweep: --fmi %r: 2 or 3 (the FMI version of our FMUs: FMI 2.0 in "
                                        "fmus/, FMI 3.0 in fmus/fmi3/)" % value], err


def test_fmus_of_the_other_version_are_refused_in_one_line(fmus_dir, fmus3_dir, tmp_path):
    """--fmi 3 on the FMI 2.0 folder, and the FMI 3.0 folder without --fmi 3 (FMI 2.0 is the
    default): a sweep never runs another version than it was asked for."""
    for fmus, args, says in [(fmus_dir, ["--fmi", "3"], "is an FMI 2.0 FMU, not FMI 3.0"),
                             (fmus3_dir, [], "is an FMI 3.0 FMU, not FMI 2.0"),
                             (fmus3_dir, ["--fmi", "2", "--engine", "fmpy"], "is an FMI 3.0 FMU, not FMI 2.0")]:
        rc, err = refused(fmus, tmp_path / "s.csv", *args)
        assert rc != 0
        assert len(err.strip().splitlines()) == 1 and says in err, err
        assert os.path.join(fmus, "CrashPlant.fmu") in err


def test_the_api_refuses_a_bad_or_contradictory_fmi(fmus_dir, fmus3_dir, tmp_path):
    out = tmp_path / "s.csv"
    with pytest.raises(ValueError, match=r"--fmi 4: 2 or 3"):
        vc.run_sweep(POINTS[:1], str(out), fmus=fmus3_dir, fmi=4, progress=False)
    with pytest.raises(ValueError, match=r"is an FMI 2.0 FMU, not FMI 3.0"):
        vc.run_sweep(POINTS[:1], str(out), fmus=fmus_dir, fmi=3, progress=False)
    with pytest.raises(ValueError, match=r"is an FMI 3.0 FMU, not FMI 2.0"):
        vc.run_case("full", "abs", 55.0, fmus=fmus3_dir, engine="fmpy")
    assert not out.exists()


def test_vdcs_fmpy_study_through_fmi3_prints_the_fmi2_result(fmus_dir, fmus3_dir, tmp_path):
    """`vdcs-fmpy-study --fmi 3` (FMU3Slave) writes the FMI 2.0 run's JSON, every digit; a bad
    --fmi and the other version's FMUs are one line."""
    out = {}
    for d, v in ((fmus_dir, "2"), (fmus3_dir, "3")):
        r = subprocess.run([FMPY_STUDY, "--fmus", d, "--fmi", v, "--case", "abs", "--speed", "55", "--t-end", "1.8",
                            "--json", str(tmp_path / (v + ".json"))], capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        out[v] = (tmp_path / (v + ".json")).read_text()
    assert out["3"] == out["2"] and '"max_pitch_deg"' in out["2"]
    for args, says in [(["--fmus", fmus_dir, "--fmi", "4"], "--fmi '4': 2 or 3"),
                       (["--fmus", fmus_dir, "--fmi", "3"], "is an FMI 2.0 FMU, not FMI 3.0")]:
        r = subprocess.run([FMPY_STUDY, *args], capture_output=True, text=True, timeout=120)
        assert r.returncode != 0 and len(r.stderr.strip().splitlines()) == 1 and says in r.stderr, r.stderr


def test_optimize_through_fmi3_finds_the_fmi2_trials(fmus_dir, fmus3_dir, engine_bin, tmp_path):
    """`vdcs-sweep optimize --fmi 3`: the same seeded trials as through FMI 2.0, the same
    objective values and points table, and the study command it prints says --fmi 3."""
    runs = {}
    for d, v in ((fmus_dir, "2"), (fmus3_dir, "3")):
        r = subprocess.run([SWEEP, "optimize", "--fmus", d, "--fmi", v, "--storage", str(tmp_path / (v + ".db")),
                            "--cases", "under_pitch", "--speeds", "55", "--param", "under_pitch_target_deg=0:5",
                            "--objective", "max_pitch_deg", "--trials", "3", "--startup-trials", "3", "--workers", "1",
                            "--seed", "3", "--no-progress", "--best-json", str(tmp_path / (v + ".json"))],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        runs[v] = r.stdout
    assert (tmp_path / "3.json").read_text() == (tmp_path / "2.json").read_text()
    assert table(tmp_path / "3.csv") == table(tmp_path / "2.csv")
    assert "cargo run --release --bin study -- --fmi 3 --set " in runs["3"]
    assert "-- --set " in runs["2"] and "--fmi" not in runs["2"]
