"""Run one of the study's SSP files (results/ssp/<case>.ssp) with fmpy's SSP runner.

What fmpy's `fmpy.ssp.simulation.simulate_ssp` (fmpy 0.3) cannot do, and
what this module does about it:

- It ignores the file's ParameterBindings: run as is, every FMU keeps its
  defaults (the plant's v0, d0 are a free-rolling car's, so a braked case
  never reaches the barrier) and nothing says so. `parameter_set` reads the bindings the study wrote and passes them as
  fmpy's parameter set; `simulate` raises if the car never reached the
  barrier.
- It starts every connector at 0, so in its first step every input is 0,
  where the study's master feeds the first step with the outputs after
  initialization. The SSP files of a study run with `--zero-first-inputs`
  (v0 and d0 solved for that convention) are reproduced to 1e-9; those of
  the default study are not (its under-pitch cell at 70 km/h moves by a few
  per cent, the ABS having started one step late). For the default study's
  own cells from Python use vdcs_crash.fmpy_master (vdcs-fmpy-study).
- It runs a fixed time (no rest rule): give a `stop_time` after the maxima
  (the maxima are running maxima kept by the plant, so any later end gives
  the same), as the study's `--t-end` does.
- It loads every FMU as FMI 1.0 or 2.0 (FMU1Slave, FMU2Slave): the SSP
  files of a `study --fmi 3` hold the FMI 3.0 FMUs (their .ssd is the
  FMI 2.0 one, byte for byte: SSP 1.0 types are not FMI's), which it cannot
  load. `simulate` runs those with `run_ssp`: the same loop as fmpy's
  runner, over fmpy's reading of the .ssd, with FMU3Slave for an FMI 3.0
  component -- on an FMI 2.0 file it gives fmpy's results bit for bit, on
  the FMI 3.0 file the same again.

    python -m vdcs_crash.ssp results/ssp/under_pitch.ssp --stop-time 3.0

tests/python/test_ssp.py runs every case's SSP through `simulate` and
compares with the study's master.
"""

from __future__ import annotations

import argparse
import io
import math
import os
import shutil
import sys
import xml.etree.ElementTree as ET
import zipfile
from typing import Any

import numpy as np
from fmpy import extract
from fmpy.ssp.simulation import add_path, simulate_ssp
from fmpy.ssp.ssd import Component, Parameter, ParameterSet, find_connectors, get_connections, read_ssd

from . import fmpy_master as fs

# study.csv's maxima and the plant outputs they come from, with their factor
MAXIMA = {"max_deformation_m": ("plant.max_crush", 1.0), "max_deceleration_g": ("plant.max_decel_g", 1.0),
          "max_pitch_deg": ("plant.max_pitch", 180.0 / math.pi),
          "max_pitch_acc_deg_s2": ("plant.max_pitch_acc", 180.0 / math.pi)}


def parameter_set(ssp: str) -> ParameterSet:
    """The parameter values the study wrote into the .ssd, as fmpy's parameter set."""
    ssd = read_ssd(ssp, validate=True)
    written = []
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for ps in b.parameterValues:
                written += [Parameter(name=c.name + "." + p.name, type=p.type, value=p.value) for p in ps.parameters]
    if not written:
        raise ValueError(f"{ssp}: no parameter values in its ParameterBindings")
    return ParameterSet(name="study", parameters=written)


def simulate(ssp: str, stop_time: float, step: float = 1e-3) -> np.ndarray:
    """simulate_ssp with the file's own parameters, stepping `step` until `stop_time`.

    Stops half a step early, since fmpy loops while its accumulated time is
    below stop_time. Raises RuntimeError when the car never reached the
    barrier (no crush by the end). A file holding an FMI 3.0 FMU (a
    `study --fmi 3`'s) runs with `run_ssp`, which fmpy's runner cannot."""
    run = simulate_ssp if all(v.startswith("2.") for v in fmi_versions(ssp).values()) else run_ssp
    res: np.ndarray = run(ssp, stop_time=stop_time - step / 2, step_size=step, parameter_set=parameter_set(ssp))
    if not res["plant.max_crush"][-1] > 0.0:
        raise RuntimeError(f"{ssp}: the car did not reach the barrier by t = {stop_time} s")
    return res


def fmi_versions(ssp: str) -> dict[str, str]:
    """The fmiVersion of every FMU in the file's resources/, by its name there."""
    out = {}
    with zipfile.ZipFile(ssp) as z:
        for name in z.namelist():
            if name.startswith("resources/") and name.endswith(".fmu"):
                with zipfile.ZipFile(io.BytesIO(z.read(name))) as fmu:
                    out[name] = ET.fromstring(fmu.read("modelDescription.xml")).get("fmiVersion", "")
    return out


def _typed(var: Any, x: float) -> Any:
    """A value read as a float, typed as fmpy's runner records it (bool, int or float)."""
    if var.type == "Boolean":
        return x != 0.0
    if var.type in ("Real", "Float32", "Float64"):
        return x
    return int(x)


def _parameter(text: str) -> float:
    """A ParameterValues literal (1.5, 2, true) as the float fmpy_master.put converts."""
    literal = text.strip()
    if literal in ("true", "false"):
        return 1.0 if literal == "true" else 0.0
    return float(literal)


class _Member:
    """One Component of the .ssd: its FMU unpacked (fmpy_master.Unit) and instantiated."""

    def __init__(self, component: Any, folder: str) -> None:
        self.c = component
        self.unit = fs.Unit(os.path.join(folder, component.source))
        self.slave = self.unit.slave(component.name)

    def start(self, t0: float, parameters: ParameterSet) -> None:
        """As fmpy's instantiate_fmu: the start time, the parameters named component.variable, init."""
        if not self.unit.fmi3:
            self.slave.setupExperiment(startTime=t0)
        for p in parameters.parameters:
            if p.name.startswith(self.c.name + "."):
                fs.put(self.slave, self.unit.vars[p.name[len(self.c.name) + 1:]], _parameter(p.value))
        if self.unit.fmi3:
            self.slave.enterInitializationMode(startTime=t0)
        else:
            self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def step(self, t: float, h: float) -> None:
        """As fmpy's do_step: inputs from their connectors, the step, outputs into theirs."""
        for k in self.c.connectors:
            if k.kind == "input":
                fs.put(self.slave, self.unit.vars[k.name], float(k.value))
        done = self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        if self.unit.fmi3 and any(done[:3]):
            raise RuntimeError("%s: fmi3DoStep at t = %r s asked for an event or the end, or returned early"
                               % (self.c.name, t))
        for k in self.c.connectors:
            if k.kind == "output":
                var = self.unit.vars[k.name]
                k.value = _typed(var, fs.get(self.slave, var))

    def free(self) -> None:
        try:
            self.slave.terminate()
        except Exception:  # an instance in the error state refuses terminate; free it anyway
            pass
        self.slave.freeInstance()
        self.unit.close()


def run_ssp(ssp: str, stop_time: float, step_size: float, parameter_set: ParameterSet,
            start_time: float = 0.0) -> np.ndarray:
    """fmpy's simulate_ssp (fmpy 0.3) for the study's flat systems, each FMU of either FMI
    version: every connector starts at 0; each step sets every component's inputs from its
    connectors, steps it and reads its outputs, then copies along the connections; a row of
    every connector per step, time += step_size while time < stop_time. Same array out."""
    ssd = read_ssd(ssp)
    if not all(isinstance(e, Component) for e in ssd.system.elements):
        raise ValueError(f"{ssp}: a nested System (the study writes flat ones)")
    add_path(ssd.system)
    connectors = find_connectors(ssd.system)
    connections = get_connections(ssd.system)
    folder = extract(ssp)
    members: list[_Member] = []
    try:
        for k in connectors:
            k.value = 0.0
        for c in ssd.system.elements:
            members.append(_Member(c, folder))
            members[-1].start(start_time, parameter_set)
        rows, t = [], start_time
        while t < stop_time:
            for m in members:
                m.step(t, step_size)
            for a, b in connections:
                b.value = a.value
            rows.append(tuple([t] + [k.value for k in connectors]))
            t += step_size
    finally:
        for m in members:
            m.free()
        shutil.rmtree(folder, ignore_errors=True)
    kinds = {bool: np.bool_, int: np.int32}
    dtype = [("time", np.float64)] + [(k.path, kinds.get(type(v), np.float64)) for k, v in zip(connectors, rows[0][1:])]
    return np.array(rows, dtype=np.dtype(dtype))


def maxima(res: np.ndarray) -> dict[str, float]:
    """The run's maxima in study.csv's columns and units."""
    return {col: abs(float(res[var][-1])) * f for col, (var, f) in MAXIMA.items()}


def main(argv: list[str]) -> int:
    """Command line: run one SSP file, print its maxima."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ssp")
    ap.add_argument("--stop-time", type=float, default=3.0)
    ap.add_argument("--step", type=float, default=1e-3)
    a = ap.parse_args(argv)
    try:
        res = simulate(a.ssp, a.stop_time, a.step)
    except (RuntimeError, ValueError, OSError) as e:
        print(f"ssp_fmpy: {e}", file=sys.stderr)
        return 1
    for k, v in maxima(res).items():
        print(f"{k} {v:.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
