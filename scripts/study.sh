#!/usr/bin/env bash
# The README's main command: build the FMUs and run the whole study.
#
#   scripts/study.sh [study options]     e.g. --threads 2, --speeds 70, --out results
#
# 1. builds the shared library (release) that every FMU contains,
# 2. packs fmus/CrashPlant.fmu, fmus/AbsController.fmu, fmus/ActiveSuspension.fmu,
# 3. runs the study through the project's FMI 2.0 master (dlopen of the .fmu
#    files): 2 scenarios x 4 VDCS cases x 5 impact speeds, writing results/
#    (see docs/study.md). Figures need a TrueType font:
#    apt-get install fonts-dejavu-core (or set VDCS_FONT).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release
cargo run --release --quiet --bin package
cargo run --release --quiet --bin study -- "$@"
