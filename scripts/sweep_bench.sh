#!/usr/bin/env bash
# Throughput of a sweep (docs/sweeps.md): the same 8 points on 1 and 2 local
# processes and on a Dask LocalCluster of 2 worker processes, ROUNDS times
# interleaved; prints points/s per run and checks that every configuration
# gave the same metrics. Usage: scripts/sweep_bench.sh [ROUNDS] [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS="${1:-2}"
OUT="${2:-results/sweep_bench}"
PY="${VDCS_PYTHON:-python3}"
mkdir -p "$OUT"
A=(--no-progress --scenarios full,offset --cases under_pitch --speeds 70
   --grid rail_scale=0.8,1.25 --grid under_pitch_target_deg=1,3)
for r in $(seq "$ROUNDS"); do
    for cfg in "1p --workers 1" "2p --workers 2" "lc2 --local-cluster 2"; do
        set -- $cfg
        name=$1; shift
        rm -f "$OUT/${name}_$r".*
        echo "== $name round $r, load $(cut -d' ' -f1-3 /proc/loadavg)"
        "$PY" scripts/vdcs_sweep.py "${A[@]}" --out "$OUT/${name}_$r.csv" "$@" 2>&1 | grep "^ran"
    done
done
"$PY" - "$OUT" <<'PYEOF'
import glob, os, sys
sys.path.insert(0, "scripts")
import vdcs_sweep as vs
files = sorted(glob.glob(os.path.join(sys.argv[1], "*.csv")))
ref = {r["key"]: r for r in vs.read_table(files[0])[1]}
same = all(ref[r["key"]][c] == r[c] for f in files for r in vs.read_table(f)[1] for c in vs.RESULT_COLUMNS)
cpu = [r["cpu_seconds"] for f in files for r in vs.read_table(f)[1]]
print("identical metrics in all %d runs: %s; crash-run CPU time per point %.2f s (mean)" % (len(files), same, sum(cpu) / len(cpu)))
sys.exit(0 if same else 1)
PYEOF
