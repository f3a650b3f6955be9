#!/usr/bin/env bash
# THE test command of the project (README, .ci/run): builds the library,
# packs the FMUs, runs every Rust test and the fmpy round-trip tests; fails
# on unformatted code or a clippy warning.
#
# Python: a venv at $VDCS_VENV (default .venv in the repository) with fmpy,
# pytest, lxml, numpy, dask distributed (the sweep test's LocalCluster), tqdm
# (the sweeps' progress bar), optuna (vdcs_sweep.py optimize), pythonfmu
# (a third-party controller FMU made with it) and pyarrow (the sweeps'
# Parquet output) from PyPI, created on first use.
#
# Skips: a check that cannot run on this machine (no valgrind, no chromium,
# no fmus/*.fmu) says SKIP with its reason; every skip of cargo test and
# pytest is collected in target/skips.log and printed at the end. In CI
# (VDCS_CI=1, set by .ci/run) every require switch is set -- VDCS_REQUIRE_VALGRIND,
# VDCS_REQUIRE_CHROMIUM, VDCS_REQUIRE_PROJECT_FMUS: the check fails instead
# of skipping -- and any skip left fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."

mkdir -p target
export VDCS_SKIP_LOG="$PWD/target/skips.log"
: >"$VDCS_SKIP_LOG"
if [ "${VDCS_CI:-}" = 1 ]; then
    export VDCS_REQUIRE_VALGRIND=1 VDCS_REQUIRE_CHROMIUM=1 VDCS_REQUIRE_PROJECT_FMUS=1
fi
# every skip with its reason; in CI, any skip is a failure
report_skips() {
    if [ -s "$VDCS_SKIP_LOG" ]; then
        echo "== skipped checks ($(wc -l <"$VDCS_SKIP_LOG")), with their reasons:"
        cat "$VDCS_SKIP_LOG"
        if [ "${VDCS_CI:-}" = 1 ]; then
            echo "skips are failures in CI (VDCS_CI=1)"
            exit 1
        fi
    fi
}

VENV="${VDCS_VENV:-.venv}"
if [ ! -x "$VENV/bin/python" ]; then
    echo "== creating the Python venv $VENV"
    python3 -m venv "$VENV"
fi
if ! "$VENV/bin/python" -c "import fmpy, pytest, lxml, numpy, distributed, tqdm, optuna, pythonfmu, pyarrow" 2>/dev/null; then
    echo "== installing fmpy pytest lxml numpy distributed tqdm optuna pythonfmu pyarrow into $VENV"
    "$VENV/bin/pip" install --quiet --upgrade pip
    "$VENV/bin/pip" install --quiet fmpy pytest lxml numpy distributed tqdm optuna pythonfmu pyarrow
fi

echo "== cargo fmt --check and cargo clippy -D warnings (the code stays clean)"
if ! cargo fmt --version >/dev/null 2>&1 || ! cargo clippy --version >/dev/null 2>&1; then
    rustup component add rustfmt clippy
fi
cargo fmt --all -- --check
cargo clippy --release --all-targets --quiet -- -D warnings

echo "== cargo build --release (the cdylib packed into every FMU)"
cargo build --release

echo "== cargo build --release --example fmi2_conformance --example dahlquist (the export layer's example models, in libraries of their own)"
cargo build --release --example fmi2_conformance --example dahlquist

echo "== packing fmus/*.fmu, fmus/fmi3/*.fmu (FMI 3.0) and the export layer's example FMUs (target/conformance, target/conformance/fmi3)"
cargo run --release --bin package -- --conformance target/conformance

echo "== cargo test --release"
cargo test --release

echo "== pytest tests/python (-rs: every skip with its reason)"
set +e
"$VENV/bin/python" -m pytest -q -rs tests/python
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
    # a broken collection (an import error in conftest, a renamed folder)
    # collects nothing: that is a failure, not a pass
    echo "pytest collected no tests (exit 5): failing"
    exit 5
fi
if [ "$rc" -ne 0 ]; then
    echo "pytest failed (exit $rc)"
    exit "$rc"
fi
report_skips
echo "== benchmarks, quick mode (checks they run; no timing is asserted)"
cargo run --release --quiet --bin bench -- --quick
"$VENV/bin/python" scripts/bench_fmpy.py --quick --trivial target/conformance/Fmi2Conformance.fmu

report_skips
echo "== all tests passed"
