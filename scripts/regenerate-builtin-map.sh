#!/usr/bin/env bash
# Regenerates the committed built-in curving map, firmware/monitor/builtin/default.map: the default
# vehicle, the standard grid, the default transition and the German track quality classes, exactly
# as `derail map build` makes them by default. Run it after a change to the model, the default
# vehicle or the map builder (builtin_map_current_test says when); it takes minutes on two cores.
# Usage: scripts/regenerate-builtin-map.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
[[ -f $build/CMakeCache.txt ]] || (cd "$root" && cmake --preset release >/dev/null)
cmake --build "$build" --target derail-map-build -j "$(nproc)"
# The map writer writes the file whole or not at all.
"$build/bin/derail-map-build" --vehicle default --out "$root/firmware/monitor/builtin/default.map"
