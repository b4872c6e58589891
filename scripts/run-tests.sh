#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Sets up everything and runs every Bezmesh test (kernel unit tests, VTK filter tests,
# image-baseline tests under Xvfb). Safe to rerun: installs only what is missing and
# rebuilds incrementally.
#
#   bash scripts/run-tests.sh              Release build in build/
#   bash scripts/run-tests.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sanitize=OFF
build="$root/build"
build_type=Release
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=ON; build="$root/build-asan"; build_type=RelWithDebInfo ;;
    -h|--help) sed -n '3,8p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "run-tests: unknown option '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

bash "$root/scripts/install-deps.sh"

start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="$build_type" -DBEZMESH_SANITIZE="$sanitize" -DBUILD_TESTING=ON
cmake --build "$build" -j "$(nproc)"
built=$(date +%s)
echo "run-tests: build took $((built - start)) s"

if [ "$sanitize" = ON ]; then
  # Tests that render switch leak detection off themselves (bezmesh_mark_opengl_test).
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi

cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --output-on-failure -j "$(nproc)" --timeout 600
echo "run-tests: tests took $(( $(date +%s) - built )) s"
