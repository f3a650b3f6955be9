"""The README's "Quick start with fmpy" runs as written: each python block,
run from a folder where fmus/ holds freshly packed FMUs, prints exactly the
text block that follows it."""

from __future__ import annotations

import os
import pathlib
import re
import subprocess
import sys

from vdcs_crash.testing.checkout import ROOT

SECTION = "## Quick start with fmpy"


def snippets() -> list[tuple[str, str]]:
    """(python code, expected output) pairs of the quick start, in order."""
    text = (ROOT / "README.md").read_text()
    assert SECTION in text, "README.md has no quick start"
    section = text.split(SECTION, 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```(\w+)\n(.*?)```", section, re.S)
    pairs = []
    for (lang, code), (next_lang, out) in zip(blocks, blocks[1:]):
        if lang == "python":
            assert next_lang == "text", "a python block of the quick start without its output"
            pairs.append((code, out))
    return pairs


def test_the_quick_start_has_the_plant_alone_and_the_coupling() -> None:
    codes = [c for c, _ in snippets()]
    assert len(codes) == 3
    assert "simulate_fmu" in codes[0] and all(p in codes[0] for p in ('"v0"', '"d0"', '"scenario"'))
    assert all(f"{n}" in codes[1] for n in ("CrashPlant", "AbsController", "ActiveSuspension"))
    assert len(codes[1].strip().splitlines()) <= 40


def test_the_fmi3_coupling_prints_what_the_fmi2_one_prints() -> None:
    """The third snippet is the coupling through fmus/fmi3/ with FMU3Slave, and
    the README promises it the FMI 2.0 coupling's output (the run checks it)."""
    (code2, out2), (code3, out3) = snippets()[1:]
    assert "FMU3Slave" in code3 and "fmus/fmi3/" in code3 and "FMU2Slave" not in code3
    assert out3 == out2
    v0d0 = re.compile(r"^v0, d0 = .*$", re.M)
    assert v0d0.search(code3).group(0) == v0d0.search(code2).group(0)


def test_every_snippet_prints_what_the_readme_says(fmus_dir: str, tmp_path: pathlib.Path) -> None:
    os.symlink(fmus_dir, tmp_path / "fmus")
    for i, (code, expected) in enumerate(snippets()):
        script = tmp_path / f"snippet{i}.py"
        script.write_text(code)
        r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True,
                           text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        assert r.stdout == expected, f"snippet {i} printed {r.stdout!r}, README says {expected!r}"


def test_the_coupled_snippet_is_the_studys_run(study_bin: str, fmus_dir: str, tmp_path: pathlib.Path) -> None:
    """The coupled snippet's initial conditions are the study's (runs.csv), its
    run hits at the nominal time and speed, and every value the README
    attributes to the study is what study.csv holds, as the README rounds it."""
    import csv
    out = tmp_path / "study"
    subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out), "--scenarios", "full",
                    "--cases", "under_pitch", "--speeds", "70", "--no-figures", "--no-ssp",
                    "--no-animations"], check=True, capture_output=True, timeout=600)
    run = next(csv.DictReader(open(out / "runs.csv")))
    row = next(csv.DictReader(open(out / "study.csv")))
    code, printed = snippets()[1]
    m = re.search(r"^v0, d0 = ([0-9.]+), ([0-9.]+)", code, re.M)
    assert m, "the coupled snippet sets v0, d0 from runs.csv"
    assert (float(m.group(1)), float(m.group(2))) == (float(run["v0_m_s"]), float(run["d0_m"]))
    assert printed.splitlines()[0] == "impact at 1.5000 s, 70.00 km/h"
    text = (ROOT / "README.md").read_text()
    quoted = re.search(r"max_deformation_m\s+([0-9.]+), max_pitch_deg ([0-9.]+)", text)
    assert quoted, "the README quotes the study's values"
    assert quoted.group(1) == "%.4f" % float(row["max_deformation_m"])
    assert quoted.group(2) == "%.4f" % float(row["max_pitch_deg"])
    assert f"max crush {quoted.group(1)} m, max pitch {quoted.group(2)} deg" in printed
