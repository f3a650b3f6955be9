#!/usr/bin/env bash
# The Python package as a user outside the repository gets it (scripts/test-all.sh runs this):
# the wheel of python/ is built with the venv VENV (its pinned setuptools, no download), installed
# into a fresh venv with its dependencies at the versions of python/constraints.txt -- from the
# wheelhouse target/wheelhouse, which the first run fills from the package registry, so later runs
# work offline -- and `vdcs-sweep` runs from a temporary folder outside the repository with the
# FMUs and the study binary named by --fmus and VDCS_STUDY_BIN. Checks: the sweep's rows, the
# package imported from the fresh venv (not the checkout), and one line (no traceback) when the
# FMUs or the binary are not named.
# Usage: scripts/wheel-check.sh VENV   (needs fmus/*.fmu and the release study binary)
set -euo pipefail
cd "$(dirname "$0")/.."
VENV="$1"
ROOT="$PWD"
STUDY_BIN="${CARGO_TARGET_DIR:-$ROOT/target}/release/study"
CONSTRAINTS="$ROOT/python/constraints.txt"
WORK="$ROOT/target/wheel"
WHEELHOUSE="$ROOT/target/wheelhouse"
rm -rf "$WORK"
mkdir -p "$WORK/dist" "$WHEELHOUSE"
"$VENV/bin/pip" wheel --quiet --no-deps --no-build-isolation -w "$WORK/dist" ./python
WHEEL="$(ls "$WORK"/dist/vdcs_crash-*.whl)"
"$VENV/bin/python" -m venv "$WORK/venv"
PIP="$WORK/venv/bin/pip"
if ! "$PIP" install --quiet --no-index --find-links "$WHEELHOUSE" -c "$CONSTRAINTS" "$WHEEL" 2>/dev/null; then
    echo "filling the wheelhouse $WHEELHOUSE from the package registry (python/constraints.txt)"
    "$PIP" download --quiet -d "$WHEELHOUSE" -c "$CONSTRAINTS" "$WHEEL"
    "$PIP" install --quiet --no-index --find-links "$WHEELHOUSE" -c "$CONSTRAINTS" "$WHEEL"
fi
OUTSIDE="$(mktemp -d)"
trap 'rm -rf "$OUTSIDE"' EXIT
cd "$OUTSIDE"
unset VDCS_FMUS VDCS_STUDY_BIN
SWEEP="$WORK/venv/bin/vdcs-sweep"
# one line, no traceback, when the FMUs or the binary are not named
for args in "--engine-bin $STUDY_BIN" "--fmus $ROOT/fmus"; do
    set +e
    # shellcheck disable=SC2086
    err="$("$SWEEP" $args --out none.csv --no-progress 2>&1 >/dev/null)"
    rc=$?
    set -e
    if [ "$rc" -eq 0 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || ! printf '%s' "$err" | grep -q -- "give --"; then
        echo "wheel: without them named, vdcs-sweep $args should say in one line what to give (status $rc): $err"
        exit 1
    fi
done
VDCS_STUDY_BIN="$STUDY_BIN" "$SWEEP" --fmus "$ROOT/fmus" --out sweep.csv --cases abs --speeds 40 \
    --grid rail_scale=0.9,1.1 --workers 1 --no-progress
"$WORK/venv/bin/python" - "$WORK/venv" <<'PYEOF'
import csv, os, sys
import vdcs_crash
where = os.path.abspath(vdcs_crash.__file__)
assert where.startswith(os.path.abspath(sys.argv[1])), "vdcs_crash imported from %s, not the wheel's venv" % where
rows = list(csv.DictReader(open("sweep.csv")))
assert len(rows) == 2 and all(r["error"] == "" for r in rows), rows
assert float(rows[0]["max_deformation_m"]) != float(rows[1]["max_deformation_m"]), "rail_scale had no effect"
print("wheel: %s, 2 points from %s: max_deformation_m %s, %s" % (os.path.basename(os.path.dirname(where)), os.getcwd(),
      rows[0]["max_deformation_m"], rows[1]["max_deformation_m"]))
PYEOF
