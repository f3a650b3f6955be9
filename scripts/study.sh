#!/usr/bin/env bash
# Builds the library, packs fmus/*.fmu, then runs the study (the `study`
# binary, when it exists). Arguments are passed to the study.
set -euo pipefail
cd "$(dirname "$0")/.."

cargo build --release
cargo run --release --bin package

if [ -f src/bin/study.rs ] || [ -f src/bin/study/main.rs ]; then
    cargo run --release --bin study -- "$@"
else
    echo "no study binary yet (src/bin/study.rs): FMUs are in fmus/"
fi
