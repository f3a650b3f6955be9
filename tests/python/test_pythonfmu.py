"""A controller FMU made with pythonfmu in the study's master: its binary
expects the interpreter's symbols in the process, so the load fails without
libpython, and with the LD_PRELOAD of docs/study.md ("Your own controller")
the study runs it in place of our ABS and names it in its provenance."""

from __future__ import annotations

import os
import pathlib
import subprocess

from vdcs_crash.testing.fixtures import libpython
from vdcs_crash.testing.fixtures import pythonfmu_brake as build_fmu


def study(study_bin: str, fmus_dir: str, fmu: pathlib.Path, out: pathlib.Path,
          preload: str | None) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    if preload:
        env["LD_PRELOAD"] = preload
    return subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out), "--controller-fmu", str(fmu),
                           "--replaces", "abs", "--cases", "abs", "--scenarios", "full", "--speeds", "55",
                           "--threads", "1", "--no-figures", "--no-ssp"],
                          env=env, capture_output=True, text=True, timeout=300)


def test_a_pythonfmu_controller_runs_with_libpython_preloaded(study_bin: str, fmus_dir: str,
                                                              tmp_path: pathlib.Path) -> None:
    assert os.path.isfile(libpython()), "this Python has no shared libpython to preload"
    fmu = build_fmu(tmp_path)
    bare = study(study_bin, fmus_dir, fmu, tmp_path / "bare", None)
    assert bare.returncode != 0
    assert "undefined symbol" in bare.stderr, bare.stderr
    ok = study(study_bin, fmus_dir, fmu, tmp_path / "preloaded", libpython())
    assert ok.returncode == 0, ok.stderr + ok.stdout
    report = (tmp_path / "preloaded" / "report.md").read_text()
    assert "ConstantBrake" in report and "in place of our abs" in report
    with open(tmp_path / "preloaded" / "runs.csv") as f:
        runs = f.read().splitlines()
    assert len(runs) == 2 and runs[1].startswith("full,abs,55,")
    # its 800 N m per wheel brake the car before the impact: a higher v0
    assert float(runs[1].split(",")[3]) > 55 / 3.6 + 1.0
