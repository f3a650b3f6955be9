#!/usr/bin/env python3
"""The coupled run driven by fmpy: how much of the time is our FMUs.

    python scripts/bench_fmpy.py [--quick] [--fmus fmus] [--trivial target/conformance/Fmi2Conformance.fmu]

1. Per FMU, the cost of one step's triple fmi2SetReal + fmi2DoStep +
   fmi2GetReal through fmpy's FMU2Slave, beside the same triple on a
   trivial FMU (the FMI layer's conformance FMU: one first-order lag).
2. A coupled run (plant + ABS + active suspension, under-pitch, full
   frontal, 70 km/h, 3.5 s at h = 1 ms) with fmpy, split into the time
   inside our C functions (each raw call timed) and the rest (fmpy and
   the Python loop).
Prints figures only; nothing is asserted (docs/performance.md).
"""

import argparse
import os
import shutil
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from vdcs_crash import fmpy_master as study

# The study's communication step and names (via `study --describe-json`, vdcs_crash.rules).
STEP = study.STEP
UNDER_PITCH_MODE = study.CASES["under_pitch"][1]


def load(path, name):
    md = read_model_description(path)
    d = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate(loggingOn=False)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    kinds = {v.name: v.type for v in md.modelVariables}
    causality = {v.name: v.causality for v in md.modelVariables}
    return s, d, vr, kinds, causality


def start(s):
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()


def real_io(vr, kinds, causality, wanted_outputs=None):
    ins = [vr[n] for n in vr if causality[n] == "input" and kinds[n] == "Real"]
    outs = [vr[n] for n in vr if causality[n] == "output" and kinds[n] == "Real"
            and (wanted_outputs is None or n in wanted_outputs)]
    return ins, outs


def triple_cost(s, ins, outs, n, h=STEP):
    """us per (setReal + doStep + getReal) via fmpy's FMU2Slave."""
    u = [0.0] * len(ins)
    t = 0.0
    t0 = time.perf_counter()
    for k in range(n):
        s.setReal(ins, u)
        s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        s.getReal(outs)
    fmpy_us = (time.perf_counter() - t0) / n * 1e6
    return fmpy_us


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--fmus", default="fmus")
    ap.add_argument("--trivial", default="target/conformance/Fmi2Conformance.fmu")
    a = ap.parse_args()
    n = 200 if a.quick else 1500
    dirs = []
    print("== fmpy: setReal + doStep + getReal per step (us) through FMU2Slave")
    plant_path = os.path.join(a.fmus, study.PLANT_FMU)
    abs_path = os.path.join(a.fmus, study.ABS_FMU)
    sus_path = os.path.join(a.fmus, study.SUSPENSION_FMU)
    # Plant outputs read by a controller.
    _, d1, vr_a, k_a, c_a = load(abs_path, "probe_a")
    _, d2, vr_s, k_s, c_s = load(sus_path, "probe_s")
    dirs += [d1, d2]
    read_by_controllers = {x for x in vr_a if c_a[x] == "input"} | {x for x in vr_s if c_s[x] == "input"}
    cases = [("CrashPlant (pre-crash, 70 km/h)", plant_path, read_by_controllers),
             ("AbsController", abs_path, None), ("ActiveSuspension", sus_path, None)]
    if os.path.exists(a.trivial):
        cases.append(("trivial FMU (conformance lag)", a.trivial, None))
    else:
        print(f"   (no trivial FMU at {a.trivial}: cargo run --release --bin package -- --conformance target/conformance)")
    for label, path, wanted in cases:
        s, d, vr, kinds, caus = load(path, "bench")
        dirs.append(d)
        if path == plant_path:
            s.setReal([vr[study.P_V0], vr[study.P_D0]], [70 / 3.6, study.FAR_AWAY])
        start(s)
        ins, outs = real_io(vr, kinds, caus, wanted)
        f = triple_cost(s, ins, outs, n)
        print(f"fmpy triple {label:<32} {f:7.2f} us ({len(ins)} inputs, {len(outs)} outputs)")
        s.terminate()
        s.freeInstance()

    print("== fmpy coupled run: plant + ABS + active suspension (under-pitch), full frontal 70 km/h, 3.5 s, h = 1 ms")
    comps = {}
    for name, path in ((study.PLANT, plant_path), (study.ABS, abs_path), (study.SUSPENSION, sus_path)):
        s, d, vr, kinds, caus = load(path, name)
        dirs.append(d)
        comps[name] = (s, vr, kinds, caus)
    p = comps[study.PLANT]
    p[0].setInteger([p[1][study.P_SCENARIO]], [study.SCENARIOS["full"]])
    p[0].setReal([p[1][study.P_V0], p[1][study.P_D0]], [33.862, 40.099])
    sus = comps[study.SUSPENSION]
    sus[0].setInteger([sus[1][study.AS_MODE]], [UNDER_PITCH_MODE])
    sus[0].setReal([sus[1][study.AS_IMPACT_SPEED]], [70 / 3.6])
    for s, *_ in comps.values():
        start(s)
    # Connections by equal names (Real and Boolean outputs -> inputs).
    conns = []
    for to, (ts, tvr, tk, tc) in comps.items():
        for name in tvr:
            if tc[name] != "input" or tk[name] != "Real":
                continue
            for fr, (fs, fvr, fk, fc) in comps.items():
                if fr != to and fc.get(name) == "output":
                    conns.append((fs, fvr[name], ts, tvr[name]))
    # Group per (source, target) pair: one getReal / setReal per pair.
    groups = {}
    for fs, fv, ts, tv in conns:
        groups.setdefault((id(fs), id(ts)), (fs, ts, [], []))
        g = groups[(id(fs), id(ts))]
        g[2].append(fv)
        g[3].append(tv)
    # Time inside our C functions: wrap the raw ctypes functions fmpy calls.
    inside = [0.0]
    for s, *_ in comps.values():
        for fn in ("fmi2DoStep", "fmi2GetReal", "fmi2SetReal"):
            raw = getattr(s.dll, fn)

            def timed(*args, _raw=raw):
                t0 = time.perf_counter()
                r = _raw(*args)
                inside[0] += time.perf_counter() - t0
                return r

            timed.argtypes, timed.restype = raw.argtypes, raw.restype
            setattr(s, fn, timed)
    h = STEP
    steps = 500 if a.quick else 3500
    slaves = [c[0] for c in comps.values()]
    t0 = time.perf_counter()
    for k in range(steps):
        vals = [(ts, tv, fs.getReal(fv)) for fs, ts, fv, tv in groups.values()]
        for ts, tv, v in vals:
            ts.setReal(tv, v)
        for s in slaves:
            s.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
    total = time.perf_counter() - t0
    print(f"fmpy coupled {steps} steps: {total * 1e3:.1f} ms = {total / steps * 1e6:.1f} us/step "
          f"(real-time factor {steps * h / total:.1f}); inside our C functions "
          f"{inside[0] * 1e3:.1f} ms ({100 * inside[0] / total:.0f} %, incl. the timing wrappers' own calls), "
          f"fmpy + Python {1e3 * (total - inside[0]):.1f} ms")
    for s in slaves:
        s.terminate()
        s.freeInstance()
    for d in dirs:
        shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
