#!/usr/bin/env bash
# Regenerates the validation report docs/validation.md and its figures docs/validation/*.svg from
# the model and the reference data in tests/validation/data (the program derail-validation-report,
# the same comparisons as `ctest -L validation`). Never edit the report by hand: run this, and
# commit both in a commit that says why they changed. Needs gnuplot for the figures.
# Usage: scripts/validation-report.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
[[ -f $build/CMakeCache.txt ]] || (cd "$root" && cmake --preset release >/dev/null)
cmake --build "$build" --target derail-validation-report -j "$(nproc)"
"$build/bin/derail-validation-report" "$root/tests/validation/data" "$root/docs/validation.md" "$root/docs/validation"
