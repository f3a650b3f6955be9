#!/usr/bin/env bash
# Long memcheck runs for docs/robustness.md:
#  1. the C cycler on every FMU, VALGRIND_CYCLES (default 1000) cycles each;
#  2. an fmpy simulation of every shipped FMU (fmus/*.fmu) under valgrind:
#     blocks lost whose allocation stack passes through the FMU's library
#     are counted (Python itself is not our business).
# Needs a release build and packed FMUs (scripts/test-all.sh does both).
set -euo pipefail
cd "$(dirname "$0")/.."
VENV="${VDCS_VENV:-.venv}"
[ -x "$VENV/bin/python" ] || VENV=/work/venv
VALGRIND_CYCLES="${VALGRIND_CYCLES:-1000}" cargo test --release --test valgrind -- --nocapture | grep '^valgrind:'
STOP="${FMPY_STOP:-0.5}"
for fmu in fmus/*.fmu; do
    log="target/valgrind-fmpy-$(basename "$fmu" .fmu).log"
    PYTHONMALLOC=malloc valgrind --tool=memcheck --leak-check=full --keep-debuginfo=yes \
        --show-leak-kinds=definite,indirect --num-callers=40 --log-file="$log" \
        "$VENV/bin/python" -c "
import fmpy
r = fmpy.simulate_fmu('$fmu', stop_time=$STOP, output_interval=1e-3)
print('$fmu', len(r), 'rows')
"
    python3 - "$log" "$fmu" "$STOP" <<'PY'
import re, sys
log, fmu, stop = sys.argv[1:4]
text = open(log).read()
pid = re.search(r"^==(\d+)==", text, re.M).group(1)
records = re.split(rf"^=={pid}== \n", text, flags=re.M)
leaks = [r for r in records if re.search(r"are (definitely|indirectly) lost", r)]
errors = [r for r in records if re.search(r"Invalid (read|write|free)|uninitialised|Mismatched free", r)]
ours = lambda r: "vdcs_crash" in r
statics = lambda r: "once_lock" in r or "OnceLock" in r
ol = [r for r in leaks if ours(r)]
lost = re.search(r"definitely lost: ([\d,]+) bytes", text).group(1)
ind = re.search(r"indirectly lost: ([\d,]+) bytes", text).group(1)
print(f"fmpy under valgrind: {fmu} to t = {stop} s: process lost {lost} + {ind} bytes; "
      f"{len(ol)} loss records through our library, {sum(map(statics, ol))} of them the once-per-load "
      f"model tables (OnceLock statics, freed by no one at dlclose), {len(ol) - sum(map(statics, ol))} other; "
      f"{len(errors)} memory errors reported, {sum(map(ours, errors))} with our library on the stack ({log})")
PY
done
