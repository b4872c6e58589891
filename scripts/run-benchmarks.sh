#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Sets up everything, builds the Google Benchmark programs of Benchmarks/ and runs them,
# then prints one table: times, counters and the targets met or missed. Safe to
# rerun: installs only what is missing, rebuilds incrementally, and overwrites the results.
#
#   bash scripts/run-benchmarks.sh [--quick | --large] [--filter REGEX]
#
#   --quick          sets BEZMESH_BENCH_QUICK=1: programs skip their largest sizes
#   --large          sets BEZMESH_BENCH_LARGE=1: BenchmarkRemesh adds 1e6 triangles
#                    (Gmsh remeshes for minutes there: about 25 minutes more in all)
#   --filter REGEX   runs only the benchmarks matching REGEX (--benchmark_filter)
#   --help           prints this help
#
# Builds in build-bench/ (Release; the kernel and the VTK module, which BenchmarkStep's
# formula flow uses; no tests, no plugin); each program writes
# build-bench/results/<program>.json, which Benchmarks/print_table.py reads.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-bench"
results="$build/results"
programs=(BenchmarkKernel BenchmarkStep BenchmarkRemesh BenchmarkBoundaryError)

usage() {
  sed -n '3,17p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

quick=0
large=0
filter=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --large) large=1 ;;
    --filter)
      if [ $# -lt 2 ]; then echo "run-benchmarks: --filter needs a REGEX" >&2; exit 2; fi
      filter=$2; shift ;;
    --filter=*) filter=${1#--filter=} ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run-benchmarks: unknown option $1" >&2; usage >&2; exit 2 ;;
  esac
  shift
done

if [ "$quick" = 1 ] && [ "$large" = 1 ]; then
  echo "run-benchmarks: --quick and --large exclude each other" >&2; exit 2
fi

# Gmsh is a dependency of the benchmarks alone (the remesh-from-scratch comparison), so
# it is installed here rather than by install-deps.sh, the same idempotent way.
install_if_missing() {
  local package=$1
  if dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    return
  fi
  echo "run-benchmarks: installing $package"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "$package"
}

bash "$root/scripts/install-deps.sh"
install_if_missing libgmsh-dev

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBEZMESH_BENCHMARKS=ON \
  -DBEZMESH_WITH_VTK=ON -DBEZMESH_WITH_PLUGIN=OFF -DBUILD_TESTING=OFF
cmake --build "$build" -j "$(nproc)" --target bezmesh_kernel

# Program by program, so that one that is absent (not registered, or BenchmarkRemesh
# without Gmsh) or does not compile leaves the others to run; a stale executable of a
# program that failed to build is not run.
built=()
for program in "${programs[@]}"; do
  if cmake --build "$build" -j "$(nproc)" --target "$program"; then
    built+=("$program")
  else
    echo "run-benchmarks: $program not built (no such target, or the build error above), skipped"
  fi
done

# Results of an earlier run must not pass for this run's.
mkdir -p "$results"
for program in "${programs[@]}"; do
  rm -f "$results/$program.json"
done

export BEZMESH_BENCH_QUICK=$quick
export BEZMESH_BENCH_LARGE=$large
benchmark_args=(--benchmark_out_format=json)
if [ -n "$filter" ]; then benchmark_args+=("--benchmark_filter=$filter"); fi

# This machine's speed drifts by tens of percent over minutes: BenchmarkStep runs each
# benchmark three times, the repetitions of all benchmarks interleaved at random, and the
# table takes the median of each.
program_args() {
  if [ "$1" = BenchmarkStep ]; then
    echo "--benchmark_repetitions=3 --benchmark_enable_random_interleaving=true"
  fi
}

failed=()
for program in "${built[@]}"; do
  executable="$build/bin/$program"
  echo "run-benchmarks: running $program"
  # shellcheck disable=SC2046 # the arguments are words
  if ! "$executable" "${benchmark_args[@]}" $(program_args "$program") \
    "--benchmark_out=$results/$program.json"; then
    echo "run-benchmarks: $program failed" >&2
    failed+=("$program")
  fi
done

echo
/usr/bin/python3 "$root/Benchmarks/print_table.py" "$results"

if [ ${#failed[@]} -gt 0 ]; then
  echo "run-benchmarks: failed: ${failed[*]}" >&2
  exit 1
fi
