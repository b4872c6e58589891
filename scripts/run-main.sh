#!/usr/bin/env bash
# Sets up everything and runs Bezmesh's main job. Safe to rerun.
# Until the red-blood-cell experiment lands, the main job is the BSplineDisk example:
# a closed quadratic B-spline loop meshed with curved quadratic triangles, written as
# a .vtu (open it in ParaView) and a PNG picture, with a summary printed.
#
#   bash scripts/run-main.sh [output-folder]      (default: output/)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-"$root/output"}
build="$root/build"

bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)" --target BSplineDisk
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$build/bin/BSplineDisk" "$out"
