"""Shared fixtures: the FMUs and the study binary, built from the sources.

The FMUs are packed into target/pytest-fmus (not fmus/) so a test never runs
on a stale build; set VDCS_FMUS to use a folder of already built FMUs.
"""
import os
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))


def cargo(*args):
    subprocess.run(["cargo", *args], cwd=ROOT, check=True)


@pytest.fixture(scope="session")
def fmus_dir():
    given = os.environ.get("VDCS_FMUS")
    if given:
        return given
    out = os.path.join(ROOT, "target", "pytest-fmus")
    cargo("build", "--release", "--lib")
    cargo("run", "--release", "--quiet", "--bin", "package", "--", "--out", out)
    return out


@pytest.fixture(scope="session")
def study_bin():
    cargo("build", "--release", "--quiet", "--bin", "study")
    return os.path.join(ROOT, "target", "release", "study")


def run_master(study_bin, fmus_dir, out_dir, *args):
    """Run the Rust master; returns (study.csv rows, runs.csv rows) as dicts."""
    import csv
    subprocess.run([study_bin, "--fmus", fmus_dir, "--out", str(out_dir), "--no-figures", *args], check=True)
    with open(os.path.join(str(out_dir), "study.csv")) as f:
        study = list(csv.DictReader(f))
    with open(os.path.join(str(out_dir), "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    return study, runs
