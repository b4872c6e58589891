#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Sets up everything and runs Bezmesh's main job, the paper's experiment: eight Evans-Fung
# red blood cells, meshed with certified curved quadratic triangles, carried past a
# cylindrical obstacle by the potential flow around it, with the mesh maintained at every
# step and coarsened every 20 steps (Examples/RedBloodCells). It writes a ParaView time
# series (cells.pvd + frames/*.vtu), four PNG snapshots and statistics.csv. Safe to rerun.
#
#   bash scripts/run-main.sh [output-folder]      (default: output/red-blood-cells)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-"$root/output/red-blood-cells"}
build="$root/build"

bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)" --target RedBloodCells
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$build/bin/RedBloodCells" "$out"
