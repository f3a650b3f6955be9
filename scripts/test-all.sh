#!/usr/bin/env bash
# THE test command of the project (README, .ci/run): builds the library,
# packs the FMUs, runs every Rust test and the fmpy round-trip tests; fails
# on unformatted code or a clippy warning.
#
# Python: a venv at $VDCS_VENV (default .venv in the repository) with fmpy,
# pytest, lxml, numpy, dask distributed (the sweep test's LocalCluster), tqdm
# (the sweeps' progress bar), optuna (vdcs_sweep.py optimize) and pythonfmu
# (a third-party controller FMU made with it) from PyPI, created on first use.
set -euo pipefail
cd "$(dirname "$0")/.."

VENV="${VDCS_VENV:-.venv}"
if [ ! -x "$VENV/bin/python" ]; then
    echo "== creating the Python venv $VENV"
    python3 -m venv "$VENV"
fi
if ! "$VENV/bin/python" -c "import fmpy, pytest, lxml, numpy, distributed, tqdm, optuna, pythonfmu" 2>/dev/null; then
    echo "== installing fmpy pytest lxml numpy distributed tqdm optuna pythonfmu into $VENV"
    "$VENV/bin/pip" install --quiet --upgrade pip
    "$VENV/bin/pip" install --quiet fmpy pytest lxml numpy distributed tqdm optuna pythonfmu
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

echo "== packing fmus/*.fmu and the export layer's example FMUs (target/conformance)"
cargo run --release --bin package -- --conformance target/conformance

echo "== cargo test --release"
cargo test --release

echo "== pytest tests/python"
set +e
"$VENV/bin/python" -m pytest -q tests/python
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
    echo "pytest collected no tests"
    rc=0
fi
if [ "$rc" -ne 0 ]; then
    echo "pytest failed (exit $rc)"
    exit "$rc"
fi
echo "== benchmarks, quick mode (checks they run; no timing is asserted)"
cargo run --release --quiet --bin bench -- --quick
"$VENV/bin/python" scripts/bench_fmpy.py --quick --trivial target/conformance/Fmi2Conformance.fmu

echo "== all tests passed"
