"""The notebook API (vdcs_crash.api): the worked example of docs/sweeps.md runs as it stands there,
`run_case` is the study's run, `load_study` reads a study's folder, and a missing extra or FMU
folder is one line naming what to install or give."""

from __future__ import annotations

import os
import pathlib
import re
import subprocess
import sys

import pytest

import vdcs_crash as vc
from vdcs_crash.testing.checkout import ROOT, SWEEP, run_master
from vdcs_crash import extras, locate


def doc_example() -> str:
    """The first python block after the heading "The notebook API" of docs/sweeps.md."""
    text = (ROOT / "docs" / "sweeps.md").read_text()
    after = text[text.index("### The notebook API"):]
    m = re.search(r"```python\n(.*?)```", after, re.S)
    assert m, "docs/sweeps.md has no python block under 'The notebook API'"
    return m.group(1)


@pytest.fixture
def located(fmus_dir: str, engine_bin: str, monkeypatch: pytest.MonkeyPatch, tmp_path: pathlib.Path) -> str:
    """The FMUs and the study binary named by the environment, as for a user's notebook, in a
    folder outside the repository."""
    monkeypatch.setenv(locate.FMUS_ENV, fmus_dir)
    monkeypatch.setenv(locate.STUDY_BIN_ENV, engine_bin)
    monkeypatch.chdir(tmp_path)
    return fmus_dir


def test_the_worked_example_of_docs_sweeps_runs(located: str, tmp_path: pathlib.Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    exec(compile(doc_example(), "docs/sweeps.md", "exec"), {})
    out = capsys.readouterr().out
    assert "ABS, mu_o 0.8:" in out and "rail_scale" in out
    df = vc.load_sweep(str(tmp_path / "example_sweep.csv"))
    assert len(df) == 4 and set(df["rail_scale"]) == {0.9, 1.1}
    # the under-pitch target acts: 3 deg nose up gives another maximum pitch than 1 deg
    by = df.groupby("under_pitch_target_deg")["max_pitch_deg"].mean()
    assert by[1.0] != by[3.0]


def test_run_case_is_the_studys_run(located: str, study_bin: str, tmp_path: pathlib.Path) -> None:
    study, runs = run_master(study_bin, located, tmp_path / "study", "--no-ssp", "--no-animations",
                             "--scenarios", "offset", "--cases", "abs", "--speeds", "40")
    row = vc.run_case("offset", "abs", 40.0)
    assert row["v0"] == float(runs[0]["v0_m_s"])
    for c in ("max_pitch_deg", "max_yaw_deg", "max_deformation_m"):
        assert row[c] == pytest.approx(float(study[0][c]), rel=1e-9, abs=1e-12), c
    loaded = vc.load_study(str(tmp_path / "study"))
    assert list(loaded.study.columns) == list(study[0]) and len(loaded.runs) == 1
    assert loaded.study["max_pitch_deg"][0] == pytest.approx(row["max_pitch_deg"], rel=1e-9)


def test_a_failing_case_raises_with_the_engines_reason(located: str) -> None:
    with pytest.raises(RuntimeError, match="mu_o"):
        vc.run_case("full", "abs", 40.0, {"CrashPlant.mu_o": -1.0})


def test_outside_a_checkout_the_message_says_what_to_give(monkeypatch: pytest.MonkeyPatch,
                                                          tmp_path: pathlib.Path) -> None:
    # as for an installed wheel: no checkout around the package, nothing in the environment
    monkeypatch.setattr(locate, "checkout", lambda: None)
    monkeypatch.delenv(locate.FMUS_ENV, raising=False)
    monkeypatch.delenv(locate.STUDY_BIN_ENV, raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(locate.NotFound, match=r"give --fmus DIR \(or set VDCS_FMUS=DIR\)"):
        vc.run_case()
    with pytest.raises(locate.NotFound, match=r"give --engine-bin PATH \(or set VDCS_STUDY_BIN=PATH\)"):
        vc.run_case(fmus=str(tmp_path))
    assert locate.fmus_dir("given") == "given" and locate.study_bin("given") == "given"


def test_a_folder_without_fmus_is_one_line(tmp_path: pathlib.Path) -> None:
    empty = tmp_path / "nothing"
    empty.mkdir()
    r = subprocess.run([SWEEP, "--fmus", str(empty), "--out", str(tmp_path / "s.csv"), "--no-progress"],
                       capture_output=True, text=True, cwd=str(tmp_path))
    assert r.returncode != 0 and "Traceback" not in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "not a readable FMU" in r.stderr, r.stderr


def test_a_missing_extra_is_one_line_naming_it(tmp_path: pathlib.Path) -> None:
    shadow = tmp_path / "no-optuna"
    shadow.mkdir()
    (shadow / "optuna.py").write_text("raise ImportError('no module named optuna')\n")
    code = ("import vdcs_crash as vc\n"
            "try:\n    vc.run_optimization({'x': (0, 1)}, 'max_pitch_deg', storage='o.db')\n"
            "except Exception as e:\n    print(type(e).__name__, e)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=str(tmp_path),
                       env=dict(os.environ, PYTHONPATH=str(shadow)))
    assert r.stdout.startswith("MissingExtra optimize needs the [optimize] extra: pip install vdcs-crash[optimize]"), \
        r.stdout + r.stderr
    assert issubclass(extras.MissingExtra, ImportError)


def test_a_cluster_without_the_dask_extra_is_one_line(tmp_path: pathlib.Path) -> None:
    shadow = tmp_path / "no-distributed"
    shadow.mkdir()
    (shadow / "distributed.py").write_text("raise ImportError('no module named distributed')\n")
    r = subprocess.run([SWEEP, "--local-cluster", "1", "--out", str(tmp_path / "s.csv"), "--no-progress"],
                       capture_output=True, text=True, cwd=str(tmp_path), env=dict(os.environ, PYTHONPATH=str(shadow)))
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert r.stderr.startswith("--local-cluster needs the [dask] extra: pip install vdcs-crash[dask]"), r.stderr
    assert not (tmp_path / "s.csv").exists()
