#!/usr/bin/env bash
# Sweep engines side by side (docs/sweeps.md, docs/performance.md): the same points through the
# study binary (one run per point, as `study --threads 1`), the Rust engine and the fmpy engine
# of vdcs-sweep (the vdcs_crash package, `pip install -e python`) on one local process each, ROUNDS times interleaved; prints wall and
# CPU time, points per second per core (points / CPU seconds: the machine may be shared) and the
# ratios, and checks that all of them gave the same metrics (to 1e-9; says whether bit for bit).
# Then a sweep of 40 crash-only variants (rail_scale x 10 at 25, 40, 55, 70 km/h, full frontal,
# under-pitch: parameters that act only after contact) through the Rust engine, points per CPU s.
# Usage: scripts/sweep_bench.sh [ROUNDS] [OUTDIR]   (VDCS_PYTHON: the Python with vdcs_crash
# installed; VDCS_BENCH_BIN: another study binary for the crash-only sweep, e.g. a build of
# main, run alternating with this one)
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS="${1:-1}"
OUT="${2:-results/sweep_bench}"
PY="${VDCS_PYTHON:-python3}"
mkdir -p "$OUT"
cargo build --release --quiet
# the study binary of this build (cargo's target folder may be elsewhere)
export SWEEP_BENCH_STUDY="${CARGO_TARGET_DIR:-target}/release/study"
[ -f fmus/CrashPlant.fmu ] || cargo run --release --quiet --bin package
"$PY" - "$ROUNDS" "$OUT" <<'PYEOF'
import os, resource, subprocess, sys, time
from vdcs_crash import sweep as vs
SWEEP = os.path.join(os.path.dirname(sys.executable), "vdcs-sweep")
rounds, out = int(sys.argv[1]), sys.argv[2]
STUDY = os.environ["SWEEP_BENCH_STUDY"]
# The study's 40 points (both scenarios, the four cases, 25-85 km/h), no parameter changed, so
# that the study binary runs exactly the same co-simulations.
AXES = ["--scenarios", "full,offset", "--cases", "free_rolling,abs,anti_pitch,under_pitch",
        "--speeds", "25,40,55,70,85"]
N = 40

def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)

configs = {
    "study binary": lambda d: [STUDY, "--out", d, "--threads", "1", "--no-figures", "--no-ssp"]
                              + AXES,
    "rust engine": lambda d: [SWEEP, "--engine", "rust", "--engine-bin", STUDY, "--workers", "1",
                              "--no-progress", "--out", os.path.join(d, "sweep.csv")] + AXES,
    "fmpy engine": lambda d: [SWEEP, "--engine", "fmpy", "--workers", "1",
                              "--no-progress", "--out", os.path.join(d, "sweep.csv")] + AXES,
}
times = {name: [] for name in configs}
for r in range(1, rounds + 1):
    for name, cmd in configs.items():
        d = os.path.join(out, "%s_%d" % (name.split()[0], r))
        subprocess.run(["rm", "-rf", d])
        os.makedirs(d)
        load = open("/proc/loadavg").read().split()[:3]
        wall, cpu = timed(cmd(d))
        times[name].append((wall, cpu))
        print("round %d %-13s %6.2f s wall %6.2f s CPU  (load %s)" % (r, name, wall, cpu, " ".join(load)))
print()
print("%-13s %9s %9s %14s %16s" % ("", "wall s", "CPU s", "points/s/core", "CPU s per point"))
best = {}
for name, ts in times.items():
    wall, cpu = min(w for w, _ in ts), min(c for _, c in ts)
    best[name] = cpu
    print("%-13s %9.2f %9.2f %14.2f %16.4f" % (name, wall, cpu, N / cpu, cpu / N))
# The sweep's fixed cost (Python, its imports, reading the modelDescriptions and the table): the
# same command again, with every point already in its table.
fixed = min(timed(configs["rust engine"](os.path.join(out, "rust_%d" % r)))[1] for r in range(1, rounds + 1))
print("rust engine / fmpy engine, points per CPU second: %.1fx" % (best["fmpy engine"] / best["rust engine"]))
print("rust engine cost per point / study binary cost per run: %.2f (%.2f without the sweep's fixed %.2f s "
      "of CPU: a rerun with nothing to do)" % (best["rust engine"] / best["study binary"],
                                               (best["rust engine"] - fixed) / best["study binary"], fixed))
# The same metrics: both engines' tables and the study binary's study.csv.
import csv
rust = {(x["scenario"], x["case"], x["speed_kmh"]): x for x in vs.read_table(os.path.join(out, "rust_1", "sweep.csv"))[1]}
fmpy = {(x["scenario"], x["case"], x["speed_kmh"]): x for x in vs.read_table(os.path.join(out, "fmpy_1", "sweep.csv"))[1]}
with open(os.path.join(out, "study_1", "study.csv")) as f:
    study = {(x["scenario"], x["case"], float(x["speed_kmh"])): x for x in csv.DictReader(f)}
worst, exact = 0.0, True
for k, a in rust.items():
    for c in vs.RESULT_COLUMNS:
        if isinstance(a[c], float):
            worst = max(worst, abs(a[c] - fmpy[k][c]) / max(abs(a[c]), 1e-12))
        exact &= a[c] == fmpy[k][c]
    for c in vs.fs.STUDY_COLUMNS:
        worst = max(worst, abs(a[c] - float(study[k][c])) / max(abs(a[c]), 1e-12))
        exact &= a[c] == float(study[k][c])
print("same metrics (study binary, rust, fmpy; %d points): largest relative difference %.1e, bit for bit: %s"
      % (len(rust), worst, exact))
ok = worst <= 1e-9 and len(rust) == N
# Crash-only variants: the points of one speed share the initial-speed solve.
CRASH_ONLY = ["--scenarios", "full", "--cases", "under_pitch", "--speeds", "25,40,55,70",
              "--grid", "rail_scale=0.7,0.8,0.9,1.0,1.1,1.2,1.3,1.4,1.5,1.6"]
bins = {"this build": STUDY}
if os.environ.get("VDCS_BENCH_BIN"):
    bins["VDCS_BENCH_BIN"] = os.environ["VDCS_BENCH_BIN"]
crash = {name: [] for name in bins}
for r in range(1, rounds + 1):
    for i, (name, binary) in enumerate(bins.items()):
        d = os.path.join(out, "crash_only_%d_%d" % (i, r))
        subprocess.run(["rm", "-rf", d])
        os.makedirs(d)
        _, cpu = timed([SWEEP, "--engine", "rust", "--engine-bin", binary,
                        "--workers", "1", "--no-progress", "--out", os.path.join(d, "sweep.csv")] + CRASH_ONLY)
        crash[name].append(cpu)
        print("round %d crash-only sweep, %-14s %6.2f s CPU  %6.2f points/s/core" % (r, name, cpu, 40 / cpu))
for name, ts in crash.items():
    print("crash-only sweep (40 points), %-14s best %6.2f s CPU, %6.2f points per CPU second"
          % (name, min(ts), 40 / min(ts)))
sys.exit(0 if ok else 1)
PYEOF
