#!/usr/bin/env bash
# Sets up everything and runs Bezmesh's main job. Safe to rerun.
# Until the moving red-blood-cell experiment lands, the main job is the MeshCells example:
# a grid of Evans-Fung red blood cells (closed quadratic B-splines) meshed with certified
# curved quadratic triangles, written as a .vtu (open it in ParaView), a .vtp of the
# B-spline control polygons and a PNG picture, with a summary printed.
#
#   bash scripts/run-main.sh [output-folder]      (default: output/)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-"$root/output"}
build="$root/build"

bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)" --target MeshCells
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$build/bin/MeshCells" "$out"
