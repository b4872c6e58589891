#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Soak test: 64 Evans-Fung red blood cells stepped 5000 times by bezmesh built with
# AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/), resident memory sampled
# every 500 steps. Each cell sits at the centre of its own square of a cellular
# (Taylor-Green) flow whose sides are streamlines, so cells never meet nor leave the flow.
# The flow's strength goes as cos(pi t / 50): by t = 25 it twists every cell (its centre
# turns a full turn, its rims 1.6 rad less), by t = 50 (500 steps) it has untwisted it,
# and then the other way; the maintenance refines, flips, smooths and coarsens (every 10
# steps) all the way, and the cells are back in their shapes at every sample. Prints a
# table (step, triangles, resident and peak memory) and exits 1 when a step fails, a
# sanitizer reports anything (leaks are checked at exit), or the memory at the end exceeds
# 1.2 times the memory at the first sample. Safe to rerun: sets up and builds only what is
# missing.
#
# How exact a sample's step is: bezmesh writes a frame every --sample-every steps, and the
# script polls (every 10 ms) for the frame of the next sampled step; once it is in place it
# reads VmRSS and VmHWM from /proc/PID/status. So the sample of step s is taken while
# bezmesh makes one of the steps after s: step s + 1 when a step takes longer than the poll
# and the machine's scheduling delay (as at the defaults, under the sanitizers), a few
# steps later on small runs of a Release build. The table's triangles are step s's row of
# stats.csv. The run goes --sample-every / 10 steps (20 at least) past the last sample, so
# that bezmesh still runs when that sample is taken, on small runs of a Release build too.
#
#   bash scripts/soak.sh [OPTION VALUE]...
#     --copies N        cells, on a grid of --rows rows                     [64]
#     --rows N          rows of the grid (must divide --copies)             [8]
#     --steps N         steps of dt = 0.1 (a multiple of --sample-every)    [5000]
#     --sample-every N  steps between memory samples                        [500]
#     --max-ratio X     largest memory at the end over the first sample     [1.2]
#     --output DIR      bezmesh's output folder, and soak.log (bezmesh's stderr)
#                                                                          [output/soak]
#     --program PATH    a bezmesh already built (skips the set-up and the build)
#     --help            this text
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
copies=64
rows=8
steps=5000
sample_every=500
max_ratio=1.2
out="$root/output/soak"
program=""

usage_error() {
  echo "soak: $1 (try --help)" >&2
  exit 2
}
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) sed -n '3,34p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --copies | --rows | --steps | --sample-every | --max-ratio | --output | --program)
      [ $# -ge 2 ] || usage_error "$1 needs a value"
      case "$1" in
        --copies) copies=$2 ;;
        --rows) rows=$2 ;;
        --steps) steps=$2 ;;
        --sample-every) sample_every=$2 ;;
        --max-ratio) max_ratio=$2 ;;
        --output) out=$2 ;;
        --program) program=$2 ;;
      esac
      shift 2 ;;
    *) usage_error "unknown option '$1'" ;;
  esac
done
for value in "$copies" "$rows" "$steps" "$sample_every"; do
  [[ $value =~ ^[1-9][0-9]*$ ]] || usage_error "'$value' is not a positive whole number"
done
[[ $max_ratio =~ ^[0-9]*\.?[0-9]+$ ]] || usage_error "--max-ratio '$max_ratio' is not a number"
[ $((copies % rows)) -eq 0 ] || usage_error "--rows $rows does not divide --copies $copies"
[ $((steps % sample_every)) -eq 0 ] ||
  usage_error "--steps $steps is not a multiple of --sample-every $sample_every"

if [ -z "$program" ]; then
  build="$root/build-asan"
  bash "$root/scripts/install-deps.sh"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBEZMESH_SANITIZE=ON -DBUILD_TESTING=ON
  cmake --build "$build" -j "$(nproc)" --target bezmesh
  program="$build/bin/bezmesh"
fi
[ -x "$program" ] || usage_error "--program '$program' is not an executable"
if ldd "$program" | grep -q libasan && ldd "$program" | grep -q libubsan; then
  instrumented="AddressSanitizer + UndefinedBehaviorSanitizer"
else
  instrumented="none (not a sanitizer build)"
fi

# The flow: stream function psi = A sin(k x) sin(k y) cos(w t), k = pi / L, w = pi / T,
# squares of side L = 12 (a cell is 7.8 long), T = 50. Over half a period a point near a
# square's centre turns by A k^2 T / pi, a full turn for A = 2 L^2 / T.
dt=0.1
k=0.26179938779914941  # pi / 12
w=0.062831853071795865 # pi / 50
a=$(awk -v k="$k" 'BEGIN { printf "%.17g", 2 * 144 / 50 * k }')
u="$a*sin($k*x)*cos($k*y)*cos($w*t)"
v="-$a*cos($k*x)*sin($k*y)*cos($w*t)"
# Past the last sample: bezmesh is still running when that sample is taken.
tail_steps=$((sample_every / 10 > 20 ? sample_every / 10 : 20))
end_time=$(awk -v n="$((steps + tail_steps))" -v dt="$dt" 'BEGIN { printf "%.17g", n * dt }')

mkdir -p "$out"
rm -f "$out"/frame_*.vtu "$out"/bezmesh.pvd "$out"/settings.txt "$out"/stats.csv "$out"/soak.log \
  "$out"/samples.txt

# Sets rss and peak (KiB) from bezmesh's /proc/PID/status; rss is empty once it has ended.
read_memory() {
  local key value unit
  rss="" peak=""
  while read -r key value unit; do
    case "$key" in
      VmRSS:) rss=$value ;;
      VmHWM:) peak=$value ;;
    esac
  done < "/proc/$pid/status" 2>/dev/null
}

# Prints "step triangles rss_kib peak_kib seconds" (seconds since the start) for each
# sampled step, and a progress line on stderr, as the frames come (see the header); returns
# 1 when bezmesh ended before a sample. It pauses with read -t on a pipe that nothing
# writes to, so that a poll starts no process.
sample() {
  set +e
  local step frame triangles rss peak seconds pause
  exec {pause}<> <(:)
  for ((step = sample_every; step <= steps; step += sample_every)); do
    printf -v frame '%s/frame_%06d.vtu' "$out" "$step"
    until [ -e "$frame" ]; do
      kill -0 "$pid" 2>/dev/null || break
      read -r -t 0.01 -u "$pause"
    done
    read_memory
    # The table follows the frame into place at once (unless bezmesh ended in between).
    triangles=""
    while [ -n "$rss" ] && [ -z "$triangles" ]; do
      triangles=$(awk -F, -v s="$step" '$1 == s { print $3; exit }' "$out/stats.csv" 2>/dev/null)
      [ -n "$triangles" ] || kill -0 "$pid" 2>/dev/null || break
      [ -n "$triangles" ] || read -r -t 0.01 -u "$pause"
    done
    if [ ! -e "$frame" ] || [ -z "$rss" ] || [ -z "$triangles" ]; then
      echo "soak: bezmesh ended before the sample at step $step" >&2
      return 1
    fi
    seconds=$(($(date +%s) - start))
    echo "$step $triangles $rss $peak $seconds"
    echo "soak: step $step of $steps, $triangles triangles, resident $((rss / 1024)) MiB, $seconds s" >&2
  done
}

echo "soak: $copies cells, $steps steps of dt = $dt, memory every $sample_every steps; sanitizers: $instrumented"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
start=$(date +%s)
"$program" --shape cell --copies "$copies" --rows "$rows" --spacing 12,12 --shape-centre 6,6 \
  --flow formula --u "$u" --v "$v" --dt "$dt" --end-time "$end_time" \
  --boundary-tolerance 1e-4 --every "$sample_every" --output "$out" 2> "$out/soak.log" &
pid=$!
sample > "$out/samples.txt" &
sampler=$!
trap 'kill "$pid" "$sampler" 2>/dev/null || true' EXIT
status=0
wait "$pid" || status=1
wait "$sampler" || status=1
trap - EXIT
seconds=$(($(date +%s) - start))

printf '\n| step | triangles | resident MiB | peak MiB | s |\n|---|---|---|---|---|\n'
awk '{ printf "| %d | %d | %.1f | %.1f | %d |\n", $1, $2, $3 / 1024, $4 / 1024, $5 }' "$out/samples.txt"
echo
echo "soak: wall time $seconds s ($(awk -v n="$steps" -v s="$seconds" 'BEGIN { printf "%.2f", s / n }') s a step)"

if grep -Eq 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|SUMMARY: [A-Za-z]*Sanitizer' "$out/soak.log"; then
  echo "soak: FAILED: a sanitizer report in $out/soak.log" >&2
  status=1
fi
if [ "$status" -ne 0 ]; then
  echo "soak: FAILED: bezmesh failed; its last lines ($out/soak.log):" >&2
  tail -n 5 "$out/soak.log" >&2
  exit 1
fi
samples=$(wc -l < "$out/samples.txt")
if [ "$samples" -lt 2 ]; then
  echo "soak: FAILED: $samples memory samples, two at least are needed (more --steps or a smaller --sample-every)" >&2
  exit 1
fi
read -r first_step first_rss < <(awk 'NR == 1 { print $1, $3 }' "$out/samples.txt")
read -r last_step last_rss < <(awk 'END { print $1, $3 }' "$out/samples.txt")
ratio=$(awk -v a="$last_rss" -v b="$first_rss" 'BEGIN { printf "%.3f", a / b }')
echo "soak: resident memory at step $last_step / at step $first_step = $ratio (at most $max_ratio)"
if awk -v r="$ratio" -v m="$max_ratio" 'BEGIN { exit !(r > m) }'; then
  echo "soak: FAILED: resident memory grew by more than $max_ratio times" >&2
  exit 1
fi
echo "soak: passed (no failed step, no sanitizer report)"
