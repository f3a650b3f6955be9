"""docs/study.md's table of the default runs' v0 / d0 is the one
scripts/runs_table.py makes from the runs.csv of a fresh default study."""

from __future__ import annotations

import pathlib

from vdcs_crash.testing.checkout import ROOT, run_master, script

runs_table = script("runs_table")


def test_study_md_holds_the_table_of_a_fresh_default_study(study_bin: str, fmus_dir: str,
                                                          tmp_path: pathlib.Path) -> None:
    """Regenerate with the commands in scripts/runs_table.py when this fails."""
    _, runs = run_master(study_bin, fmus_dir, tmp_path, "--threads", "1", "--no-ssp")
    assert len(runs) == 40
    fresh = runs_table.markdown(tmp_path / "runs.csv")
    assert runs_table.documented(ROOT / "docs" / "study.md") == fresh, (
        "docs/study.md's v0/d0 table is not that of the current study: "
        "python scripts/runs_table.py results/runs.csv --update docs/study.md")


def test_the_table_has_one_row_per_scenario_and_case(tmp_path: pathlib.Path) -> None:
    csv = tmp_path / "runs.csv"
    csv.write_text("scenario,case,speed_kmh,v0_m_s,d0_m\nfull,abs,70,33.83741,40.08649\n"
                   "full,abs,25,21.4,21.3\n")
    table = runs_table.markdown(csv).splitlines()
    assert table[0] == "| scenario | case | 25 km/h | 70 km/h |"
    assert table[2] == "| full | abs | 21.4000 / 21.3000 | 33.8374 / 40.0865 |"
