#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Sets up everything and runs LeVeque's reversed single vortex (a disc of radius 0.15 at
# (0.5, 0.75), T = 8) over the grid N = 16, 24, 48 de Boor points, size bound H = 0, 0.05,
# 0.02, 0.01 and time step DT = 0.02, 0.01, 0.005 (36 runs, Examples/ReversedVortex),
# then a convergence table over the boundary tolerance and DT at N = 24, H = 0.01. Prints
# markdown tables: completion, peak triangles against a fresh triangulation at T/2, the
# smallest logical angle after any step, the steps below the 0.45 rad bound, the area
# change and the radial error at T. Exits 1 if a run fails or leaves the bound. Safe to
# rerun; runs on every core.
#
#   bash scripts/run-vortex-grid.sh [--quick]     (--quick: DT = 0.02 and 0.01 only)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build"
dts="0.02 0.01 0.005"
for arg in "$@"; do
  case "$arg" in
    --quick) dts="0.02 0.01" ;;
    -h|--help) sed -n '3,12p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "run-vortex-grid: unknown option '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j "$(nproc)" --target ReversedVortex

runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT
run() { # name, then the program's arguments
  local name=$1
  shift
  "$build/bin/ReversedVortex" "$@" > "$runs/$name.txt" || true
}
export -f run
export build runs
{
  for n in 16 24 48; do for h in 0 0.05 0.02 0.01; do for dt in $dts; do
    echo "grid-$n-$h-$dt $n $h $dt"
  done; done; done
  for tol in 1e-4 1e-5 1e-6 1e-7 1e-8; do for dt in 0.02 0.01 0.005; do
    echo "tolerance-$tol-$dt 24 0.01 $dt $tol"
  done; done
} | xargs -P "$(nproc)" -L 1 bash -c 'run "$@"' _

field() { sed -n "s/.*\b$2=\(\"[^\"]*\"\|[^ ]*\).*/\1/p" "$runs/$1.txt"; }
failed=0
echo "| N | H | DT | status | peak triangles | fresh at T/2 | peak / fresh | worst min angle (deg) | steps below 0.45 rad | area change | radial error at T | s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for n in 16 24 48; do for h in 0 0.05 0.02 0.01; do for dt in $dts; do
  name="grid-$n-$h-$dt"
  status=$(field "$name" status)
  peak=$(field "$name" peak); fresh=$(field "$name" fresh_half)
  ratio=$(awk -v p="$peak" -v f="$fresh" 'BEGIN { if (f > 0) printf "%.2f", p / f; else print "-" }')
  below=$(field "$name" below)
  [ "$status" = '"ok"' ] && [ "$below" = 0 ] || failed=1
  echo "| $n | $h | $dt | ${status//\"/} | $peak | $fresh | $ratio | $(field "$name" min_angle) | $below/$(field "$name" steps) | $(field "$name" area_change) | $(field "$name" radial) | $(field "$name" seconds) |"
done; done; done
echo
echo "N = 24, H = 0.01: radial error at T / area change, by boundary tolerance and DT"
echo
echo "| tolerance | DT = 0.02 | DT = 0.01 | DT = 0.005 |"
echo "|---|---|---|---|"
for tol in 1e-4 1e-5 1e-6 1e-7 1e-8; do
  row="| $tol |"
  for dt in 0.02 0.01 0.005; do
    name="tolerance-$tol-$dt"
    status=$(field "$name" status | tr -d '"')
    [ "$status" = ok ] && status="" || status=" (fails: $status)"
    row="$row $(field "$name" radial) / $(field "$name" area_change)$status |"
  done
  echo "$row"
done
exit $failed
