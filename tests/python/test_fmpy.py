"""fmpy round trip of the project's FMUs: validation and simulation with the default experiment.
The layer's example FMUs (and the hand-written FMU2Slave master on its conformance model) are
tested by crates/fmi2-export/tests/python/test_fmpy_examples.py."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from vdcs_crash.testing.checkout import all_fmu_params, require


@pytest.mark.parametrize("path", all_fmu_params())
def test_validate_finds_no_problem(path):
    fmu = require(path)
    assert validate_fmu(fmu) == []
    # the command line too: it exits with the number of problems
    cli = pathlib.Path(sys.executable).with_name("fmpy")
    done = subprocess.run([str(cli), "validate", fmu], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.mark.parametrize("path", all_fmu_params())
def test_simulate_default_experiment(path):
    fmu = require(path)
    md = read_model_description(fmu)
    result = simulate_fmu(fmu)
    de = md.defaultExperiment
    assert result["time"][0] == pytest.approx(float(de.startTime))
    assert result["time"][-1] == pytest.approx(float(de.stopTime), rel=1e-9)
    for name in result.dtype.names:
        if result[name].dtype.kind == "f":
            assert np.all(np.isfinite(result[name])), name
