"""The numbers the docs quote from the default study are those of a fresh
default study (scripts/doc_tables.py generates them; docs/study.md's v0/d0
table is checked by test_runs_table.py)."""

from __future__ import annotations

import pathlib
import subprocess

import pytest

from vdcs_crash.testing.checkout import ROOT, script

doc_tables = script("doc_tables")


@pytest.fixture(scope="module")
def fresh(study_bin: str, fmus_dir: str, tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """A default study's output folder (no figures, no SSP)."""
    out = tmp_path_factory.mktemp("default-study")
    subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out), "--threads", "1", "--no-figures",
                    "--no-ssp", "--no-animations"], check=True, stdout=subprocess.DEVNULL)
    return out


@pytest.mark.parametrize("name", sorted(doc_tables.MAKERS))
def test_the_docs_quote_a_fresh_default_study(fresh: pathlib.Path, name: str) -> None:
    """Regenerate with `python scripts/doc_tables.py results --update` after a default study."""
    doc = doc_tables.DOCS[name]
    assert doc_tables.documented(doc, name) == doc_tables.MAKERS[name](fresh), (
        f"{doc.relative_to(ROOT)}: block {name} is not that of the current study: "
        "python scripts/doc_tables.py results --update")


def test_the_stale_numbers_of_issue_22_are_gone() -> None:
    """docs/controllers.md section 3 and docs/sweeps.md no longer take 2.92 / 3.03 deg as today's under-pitch."""
    ctl = (ROOT / "docs" / "controllers.md").read_text()
    sec3 = ctl.split("## 3. ", 1)[1].split("\n## 4. ", 1)[0]
    assert "| 3.03 (-7.9 %) |" not in sec3 and "2.92 (+0.1 %)" not in sec3
    sweeps = (ROOT / "docs" / "sweeps.md").read_text()
    assert "3.03 deg" not in sweeps.split("## Worked example: the under-pitch controller", 1)[0]
    study = (ROOT / "docs" / "study.md").read_text()
    assert "not\n  recorded" not in study and "today \"not" not in study
