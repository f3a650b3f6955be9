"""The package and the scripts take the study's rules from the Rust study
(`study --describe-json`), not from constants of their own: with a study binary
that describes other rules, every value changes with it -- the FMU parameters
that act after contact and the sweeps' families too.
"""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPTS = ROOT / "scripts"


def describe(study_bin: str) -> dict:
    out = subprocess.run([study_bin, "--describe-json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def changed(rules: dict) -> dict:
    """Every value the scripts read, altered so that none matches the real one."""
    r = json.loads(json.dumps(rules))
    r["step"] = 0.00025
    r["impact"] = {k: (v * 3 if k != "contact_iterations" else v + 7) for k, v in r["impact"].items()}
    r["solver"]["max_evaluations"] += 5
    r["solver"]["scan_step"] *= 2
    r["solver"]["scan_points"] += 1
    r["solver"]["bracket_collapsed"] *= 10
    r["solver"]["slope_range"] = [0.3, 4.0]
    r["rest"] = {k: v * 1.5 for k, v in r["rest"].items()}
    r["components"] = {k: "my_" + v for k, v in r["components"].items()}
    r["fmus"] = {k: "My" + v for k, v in r["fmus"].items()}
    ids = {f[2:-4]: "My" + f[2:-4] for f in r["fmus"].values()}  # MyCrashPlant.fmu: CrashPlant -> MyCrashPlant
    r["fmu_parameters"] = [dict(p, fmu=ids[p["fmu"]], after_contact=not p["after_contact"])
                           for p in r["fmu_parameters"]]
    r["families"] = {n: dict(f, members=[ids[m.split(".")[0]] + "." + m.split(".")[1] + "_f" for m in f["members"]],
                             roles={k: [ids[m.split(".")[0]] + "." + m.split(".")[1] + "_f" for m in v]
                                    for k, v in f["roles"].items()})
                     for n, f in r["families"].items()}
    r["signals"] = {k: v + "_x" for k, v in r["signals"].items()}
    r["parameters"] = {k: v + "_p" for k, v in r["parameters"].items()}
    r["maxima"] = [m + "_m" for m in r["maxima"]]
    r["metric_columns"] = [c + "_c" for c in r["metric_columns"]]
    r["runs_columns"] = [c + "_r" for c in r["runs_columns"]]
    r["cases"] = [dict(c, name=c["name"] + "_k", label=c["label"] + " (k)") for c in r["cases"]]
    r["scenarios"] = [dict(s, name=s["name"] + "_s", plant_code=s["plant_code"] + 10, yaw_reported=not s["yaw_reported"])
                      for s in r["scenarios"]]
    r["deg"] = 57.0
    return r


PROBE = r"""
import importlib.util, json, sys
from vdcs_crash import fmpy_master as fs, rules
from vdcs_crash import sweep as vs

def script(name):
    spec = importlib.util.spec_from_file_location(name, sys.argv[1] + "/" + name + ".py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module

sc, rt = script("step_convergence"), script("runs_table")
print(json.dumps({
    "step": fs.STEP, "t_impact": fs.T_IMPACT, "speed_tolerance": fs.SPEED_TOLERANCE,
    "speed_required": fs.SPEED_REQUIRED, "speed_usable": fs.SPEED_USABLE,
    "contact_time_tolerance": fs.CONTACT_TIME_TOLERANCE, "contact_iterations": fs.CONTACT_ITERATIONS,
    "far_away": fs.FAR_AWAY, "impact_time_check": fs.IMPACT_TIME_CHECK,
    "max_evaluations": fs.MAX_EVALUATIONS, "bracket_collapsed": fs.BRACKET_COLLAPSED,
    "scan_step": fs.SCAN_STEP, "scan_points": fs.SCAN_POINTS, "slope_range": [fs.SLOPE_LOW, fs.SLOPE_HIGH],
    "rest": [fs.REST_RATE_LIMIT, fs.REST_DECEL_LIMIT, fs.REST_HOLD, fs.REST_T_MAX],
    "components": [fs.PLANT, fs.ABS, fs.SUSPENSION], "fmus": [fs.PLANT_FMU, fs.ABS_FMU, fs.SUSPENSION_FMU],
    "parameters": [fs.P_SCENARIO, fs.P_V0, fs.P_D0, fs.AS_MODE, fs.AS_IMPACT_SPEED],
    "signals": [fs.SPEED, fs.DISTANCE, fs.CONTACT, fs.PITCH_RATE, fs.YAW_RATE, fs.DECEL_G,
                fs.IMPACT_TIME, fs.IMPACT_SPEED],
    "maxima": fs.MAXIMA, "study_columns": fs.STUDY_COLUMNS, "convergence_maxima": sc.MAXIMA,
    "runs_table": [rt.SCENARIO, rt.CASE, rt.SPEED, rt.V0, rt.D0],
    "cases": fs.CASES, "scenarios": fs.SCENARIOS, "yaw": fs.YAW_REPORTED, "deg": fs.DEG,
    "sweep_step": vs.run_settings()["step"], "sweep_t_max": vs.run_settings()["t_max"],
    "after_contact": sorted(vs.points.AFTER_CONTACT),
    "rail_scale": [c + "." + v for c, v in vs.points._role(vs.RAIL_SCALE, "scaled")],
}))
"""


def probe(study_bin: str) -> dict:
    """The scripts' values, imported in a fresh interpreter that asks `study_bin`."""
    env = dict(os.environ, VDCS_STUDY_BIN=study_bin)
    out = subprocess.run([sys.executable, "-c", PROBE, str(SCRIPTS)], check=True, capture_output=True,
                         text=True, env=env).stdout
    return json.loads(out)


def expected(r: dict) -> dict:
    """What the scripts must hold for the rules `r`."""
    roles = ("plant", "abs", "suspension")
    return {
        "step": r["step"], **{k: r["impact"][k] for k in r["impact"]},
        **{k: r["solver"][k] for k in r["solver"]},
        "rest": [r["rest"][k] for k in ("rate_limit", "decel_limit", "hold", "t_max")],
        "components": [r["components"][k] for k in roles], "fmus": [r["fmus"][k] for k in roles],
        "parameters": [r["parameters"][k] for k in ("scenario", "v0", "d0", "suspension_mode",
                                                     "suspension_impact_speed")],
        "signals": [r["signals"][k] for k in ("speed", "distance", "contact", "pitch_rate", "yaw_rate",
                                              "decel_g", "impact_time", "impact_speed")],
        "maxima": r["maxima"], "study_columns": r["metric_columns"], "convergence_maxima": r["metric_columns"],
        "runs_table": r["runs_columns"][:5],
        "cases": {c["name"]: [c["uses_abs"], c["suspension_mode"]] for c in r["cases"]},
        "scenarios": {s["name"]: s["plant_code"] for s in r["scenarios"]},
        "yaw": {s["name"]: s["yaw_reported"] for s in r["scenarios"]}, "deg": r["deg"],
        "sweep_step": r["step"], "sweep_t_max": r["rest"]["t_max"],
        "after_contact": sorted(_component(r, p["fmu"]) + "." + p["name"] for p in r["fmu_parameters"]
                                if p["after_contact"]),
        "rail_scale": [_component(r, m.split(".")[0]) + "." + m.split(".")[1]
                       for m in r["families"]["rail_scale"]["roles"]["scaled"]],
    }


def _component(r: dict, fmu: str) -> str:
    """The component name of the FMU with model identifier `fmu` in the rules `r`."""
    return next(r["components"][k] for k, f in r["fmus"].items() if f == fmu + ".fmu")


def test_the_scripts_hold_the_rules_the_study_binary_describes(study_bin):
    assert probe(study_bin) == expected(describe(study_bin))


def test_a_study_with_other_rules_changes_every_value_of_the_scripts(study_bin, tmp_path):
    real = describe(study_bin)
    other = changed(real)
    rules_file = tmp_path / "rules.json"
    rules_file.write_text(json.dumps(other))
    fake = tmp_path / "study"
    fake.write_text("#!/bin/sh\nexec cat %s\n" % rules_file)
    fake.chmod(0o755)
    got, was = probe(str(fake)), expected(real)
    assert got == expected(other)
    assert [k for k in got if got[k] == was[k]] == [], "values that did not follow the study's description"


def test_a_description_of_another_format_is_refused(study_bin, tmp_path):
    other = dict(describe(study_bin), format=999)
    fake = tmp_path / "study"
    fake.write_text("#!/bin/sh\necho '%s'\n" % json.dumps(other))
    fake.chmod(0o755)
    env = dict(os.environ, VDCS_STUDY_BIN=str(fake))
    done = subprocess.run([sys.executable, "-c", "import vdcs_crash.fmpy_master"],
                          capture_output=True, text=True, env=env)
    assert done.returncode != 0 and "format 999" in done.stderr, done.stderr
