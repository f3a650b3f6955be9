#!/usr/bin/env bash
# THE test command of the project (README, .ci/run): builds the library,
# packs the FMUs, runs every Rust test (the FMI layer's from its own folder
# too) and the fmpy round-trip tests (the project's, tests/python, and the
# FMI layer's, crates/fmi2-export/tests/python); fails
# on unformatted code or a clippy warning.
#
# Python: a venv at $VDCS_VENV (default .venv in the repository) with the
# package python/ (vdcs_crash, editable) and its [test] extra -- fmpy, numpy,
# pandas, tqdm, distributed, optuna, matplotlib, pytest, lxml, pythonfmu,
# pyarrow, ruff, mypy -- at the versions of python/constraints.txt, created
# on first use and reinstalled when the venv's vdcs_crash is another
# checkout's. Then ruff and mypy --strict on every module of the package,
# and its wheel: built, installed into a fresh venv (dependencies from a
# wheelhouse in target/ once filled, so offline after the first run) and
# run from a folder outside the repository.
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
# The FMI layer's test harness (crates/fmi2-export/testing, which the root
# tests use too) names its switches after the layer, not this project.
export FMI2_EXPORT_SKIP_LOG="$VDCS_SKIP_LOG"
if [ -n "${VDCS_REQUIRE_VALGRIND:-}" ]; then
    export FMI2_EXPORT_REQUIRE_VALGRIND=1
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
# absolute: later steps run the venv's tools from other folders (python/)
VENV="$(cd "$VENV" && pwd)"
CONSTRAINTS="$PWD/python/constraints.txt"
# the venv's vdcs_crash must be this checkout's (editable), with every test dependency
if ! "$VENV/bin/python" - "$PWD/python/vdcs_crash" <<'PYEOF' 2>/dev/null || [ ! -x "$VENV/bin/vdcs-sweep" ]; then
import os, sys
import fmpy, lxml, numpy, pandas, pytest, distributed, tqdm, optuna, pythonfmu, pyarrow, matplotlib, mypy, ruff
import vdcs_crash
assert os.path.dirname(os.path.abspath(vdcs_crash.__file__)) == sys.argv[1], vdcs_crash.__file__
PYEOF
    echo "== installing python/ (vdcs_crash, editable) with its [test] extra into $VENV (python/constraints.txt)"
    # the build backend first, pinned: the editable install then needs no download of its own
    "$VENV/bin/pip" install --quiet -c "$CONSTRAINTS" setuptools
    "$VENV/bin/pip" install --quiet --no-build-isolation -c "$CONSTRAINTS" -e "python[test]"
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

echo "== cargo test --release in crates/fmi2-export (the FMI layer stands alone)"
(cd crates/fmi2-export && cargo test --release)

echo "== pytest tests/python and crates/fmi2-export/tests/python (the FMI layer's, on its example FMUs; -rs: every skip with its reason)"
set +e
"$VENV/bin/python" -m pytest -q -rs tests/python crates/fmi2-export/tests/python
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

echo "== ruff and mypy --strict on every module of the Python package"
"$VENV/bin/ruff" check python/vdcs_crash
(cd python && "$VENV/bin/mypy" --strict vdcs_crash)

echo "== the wheel: built, installed into a fresh venv, a sweep run from a folder outside the repository"
scripts/wheel-check.sh "$VENV"

echo "== benchmarks, quick mode (checks they run; no timing is asserted)"
cargo run --release --quiet --bin bench -- --quick
"$VENV/bin/python" scripts/bench_fmpy.py --quick --trivial target/conformance/Fmi2Conformance.fmu

report_skips
echo "== all tests passed"
