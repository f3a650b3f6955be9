#!/usr/bin/env bash
# Long runs of the call-sequence fuzzer on the project's FMUs (tests/fmi_fuzz.rs,
# the FMI layer's fuzzer; release build, no sanitizer; the layer's own run on
# its example FMUs is crates/fmi2-export/tests/fmi_fuzz.rs, with the same
# FMI_FUZZ_* variables): SEQUENCES sequences for each SEED, the seeds run in parallel
# on JOBS cores. Finds what the CI-sized run (240 sequences) cannot: seed
# 777 failed at its 44 739th sequence before the layer's fix of finding 7
# (docs/robustness.md; the conformance model was then in this run). Figures:
# docs/robustness.md, section 1.
#
#   scripts/fuzz-long.sh [-j JOBS] [-t SECONDS] [-s] SEQUENCES SEED [SEED...]
#
# -j JOBS     seeds run at once (default: the number of cores)
# -t SECONDS  bound on each seed's run (default 7200): a seed still running
#             then is killed and counted as failed
# -s          no run: the summary of the logs of an earlier run
# Each seed's output goes to target/fuzz-long/seed-<SEED>.log; the summary
# lists every seed's figures, the totals, and every failure with the
# FMI_FUZZ_ONLY id that re-runs it. Exit status 1 when a seed failed.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs="$(nproc)"
limit=7200
summary_only=
while getopts "j:t:s" opt; do
    case "$opt" in
        j) jobs="$OPTARG" ;;
        t) limit="$OPTARG" ;;
        s) summary_only=1 ;;
        *) sed -n '2,16p' "$0"; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
if [ "$#" -lt 2 ]; then
    sed -n '2,16p' "$0"
    exit 2
fi
sequences="$1"
shift

target="${CARGO_TARGET_DIR:-target}"
out="$target/fuzz-long"
mkdir -p "$out"

if [ -z "$summary_only" ]; then
    # build once: the harness and the cdylib it loads
    cargo build --release --quiet
    exe="$(cargo test --release --quiet -p vdcs_crash --test fmi_fuzz --no-run --message-format=json 2>/dev/null |
        python3 -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == "fmi_fuzz":
        print(m["executable"])')"
    [ -x "$exe" ] || { echo "fuzz-long: no fmi_fuzz test executable" >&2; exit 2; }

    one_seed() {
        local seed="$1"
        local log="$out/seed-$seed.log"
        local t0 rc=0
        t0="$(date +%s)"
        # no backtraces to symbolize for a panic the layer catches
        FMI_FUZZ_SEQUENCES="$sequences" FMI_FUZZ_SEED="$seed" FMI_FUZZ_TAG="fuzz-long-$seed" \
            RUST_BACKTRACE=0 \
            timeout "$limit" "$exe" --exact fuzzed_call_sequences_never_crash_and_follow_the_standard \
            --nocapture >"$log" 2>&1 || rc=$?
        if [ "$rc" -eq 124 ]; then
            echo "fuzz-long: seed $seed: timed out after $limit s (-t)" >>"$log"
        fi
        echo "fuzz-long: seed $seed: exit $rc after $(( $(date +%s) - t0 )) s" >>"$log"
    }
    export -f one_seed
    export out sequences limit exe

    started="$(date +%s)"
    printf '%s\n' "$@" | xargs -P "$jobs" -I{} bash -c 'one_seed {}'
    wall=$(( $(date +%s) - started ))
else
    wall="(earlier run)"
fi

failed=0
total_seq=0
total_calls=0
if [ -n "$summary_only" ]; then
    echo "== fuzz-long: $# seeds x $sequences sequences (the logs of an earlier run)"
else
    echo "== fuzz-long: $# seeds x $sequences sequences on $jobs cores, $wall s wall"
fi
for seed in "$@"; do
    log="$out/seed-$seed.log"
    # the final figures (the progress lines say "N sequences, M calls, T s")
    grep -E '^fuzz: ([0-9]+ sequences, [0-9]+ calls in |[0-9]+ calls illegal|slowest|digest)' "$log" || true
    tail -n 1 "$log"
    if grep -q "^test result: ok" "$log"; then
        line="$(grep -E '^fuzz: [0-9]+ sequences, [0-9]+ calls in ' "$log")"
        total_seq=$(( total_seq + $(echo "$line" | sed -E 's/^fuzz: ([0-9]+) sequences.*/\1/') ))
        total_calls=$(( total_calls + $(echo "$line" | sed -E 's/.*sequences, ([0-9]+) calls.*/\1/') ))
    else
        failed=$(( failed + 1 ))
        echo "fuzz-long: seed $seed FAILED:"
        grep -E "FMI_FUZZ_ONLY=[0-9]+" "$log" | grep -v "^fuzz: slowest" | head -n 3 || true
        grep -E "panicked at tests/" -A 2 "$log" | head -n 6 || true
    fi
done
echo "== fuzz-long: $total_seq sequences, $total_calls calls without a failure; $failed of $# seeds failed"
[ "$failed" -eq 0 ]
