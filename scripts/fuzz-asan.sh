#!/usr/bin/env bash
# Long run of the call-sequence fuzzer on the project's FMUs (tests/fmi_fuzz.rs) under
# AddressSanitizer + LeakSanitizer: the harness and the library it dlopens
# (packed into every FMU) are built by nightly rustc with
# -Zsanitizer=address, in their own target dir. Figures: docs/robustness.md.
#
#   scripts/fuzz-asan.sh [SEQUENCES [SEED]]     (default 20000 sequences, seed 1)
set -euo pipefail
cd "$(dirname "$0")/.."
export FMI_FUZZ_SEQUENCES="${1:-20000}"
export FMI_FUZZ_SEED="${2:-1}"
export FMI_FUZZ_TAG=fuzz-asan
# -rdynamic: the ASan runtime is linked into the test executable; the FMU
# libraries it dlopens resolve their __asan_* symbols against it
export RUSTFLAGS="-Zsanitizer=address -Clink-arg=-rdynamic"
export CARGO_TARGET_DIR=target/asan
# no backtraces to symbolize for a panic the layer catches
export RUST_BACKTRACE=0
# abort at the first report; leaks are reported when the process exits
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
# --target keeps the sanitizer out of build scripts and proc macros
cargo +nightly test --release --target x86_64-unknown-linux-gnu -p vdcs_crash --test fmi_fuzz -- --nocapture
