#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds and tests Bezmesh against VTK 9.1 (Debian bookworm's libvtk9-dev) in a separate
# Debian bookworm root, since libvtk9-dev conflicts with the ParaView packages the normal
# build uses. As root; safe to rerun: the root is made once (debootstrap) and reused, apt
# installs only what is missing, the current tree (tracked and untracked, not ignored files)
# replaces the root's copy and the build there is incremental. Not part of .ci/run.
#
#   bash scripts/check-vtk91.sh                 root in /srv/bookworm-vtk91
#   BEZMESH_VTK91_ROOT=DIR bash scripts/check-vtk91.sh
#
# Builds the VTK module, the bezmesh command, the examples and the tests, and runs every test
# the build defines under Xvfb (image tests included), then prints a summary. Not built: the
# ParaView plugin and its tests (no ParaView in the root), the Python package and its tests
# (-DBEZMESH_WITH_PYTHON=OFF: this is the C++ check) and the fuzz target (no clang++).
set -euo pipefail

root_dir=${BEZMESH_VTK91_ROOT:-/srv/bookworm-vtk91}
mirror=${BEZMESH_DEBIAN_MIRROR:-http://deb.debian.org/debian}
tree=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source_in_root=/src/bezmesh
build_in_root=/build/bezmesh-vtk91
jobs=$(nproc)

case "${1:-}" in
  -h|--help) sed -n '3,15p' "${BASH_SOURCE[0]}"; exit 0 ;;
  "") ;;
  *) echo "check-vtk91: unknown option '$1' (try --help)" >&2; exit 2 ;;
esac
if [ "$(id -u)" -ne 0 ]; then
  echo "check-vtk91: needs root (debootstrap, mount, chroot)" >&2
  exit 1
fi

packages=(
  g++ cmake make
  libvtk9-dev
  libeigen3-dev libnlopt-cxx-dev libgtest-dev libgmp-dev
  python3 openmpi-bin
  xvfb xauth libgl1-mesa-dri
)

start=$(date +%s)

# The root: debootstrap once (a root is complete when its apt-get exists).
if [ ! -x "$root_dir/usr/bin/apt-get" ]; then
  if ! command -v debootstrap >/dev/null; then
    echo "check-vtk91: installing debootstrap"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap
  fi
  echo "check-vtk91: creating the bookworm root in $root_dir"
  debootstrap --variant=minbase bookworm "$root_dir" "$mirror"
fi

# The root's /proc and /dev/shm (OpenMPI and Xvfb use shared memory) for this run only.
mounted=()
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount "${mounted[$i]}" || echo "check-vtk91: could not unmount ${mounted[$i]}" >&2
  done
}
trap cleanup EXIT
mount_in_root() { # TYPE DIR
  local target="$root_dir$2"
  mkdir -p "$target"
  if ! mountpoint -q "$target"; then
    mount -t "$1" "$1" "$target"
    mounted+=("$target")
  fi
}
mount_in_root proc /proc
mount_in_root tmpfs /dev/shm

in_root() {
  chroot "$root_dir" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 \
    DEBIAN_FRONTEND=noninteractive "$@"
}

missing=()
for p in "${packages[@]}"; do
  if ! in_root dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "check-vtk91: installing in the root: ${missing[*]}"
  in_root apt-get update -q
  in_root apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
vtk_version=$(in_root dpkg-query -W -f='${Version}' libvtk9-dev)

# The current tree replaces the root's copy; tar keeps the modification times, so the build
# recompiles only what changed.
echo "check-vtk91: copying $tree to $root_dir$source_in_root"
rm -rf "$root_dir$source_in_root"
mkdir -p "$root_dir$source_in_root"
(cd "$tree" && git ls-files -z --cached --others --exclude-standard |
  while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done |
  tar --null -T - -cf -) | tar -C "$root_dir$source_in_root" -xf -

prepared=$(date +%s)
mkdir -p "$root_dir$build_in_root"
in_root cmake -S "$source_in_root" -B "$build_in_root" -DCMAKE_BUILD_TYPE=Release \
  -DBUILD_TESTING=ON -DBEZMESH_WITH_PLUGIN=OFF -DBEZMESH_WITH_PYTHON=OFF |
  tee "$root_dir$build_in_root.configure.log"
if ! grep -q "^-- Bezmesh: VTK 9\.1\." "$root_dir$build_in_root.configure.log"; then
  echo "check-vtk91: the configuration did not find VTK 9.1" >&2
  exit 1
fi
in_root nice -n 10 cmake --build "$build_in_root" -j "$jobs"
built=$(date +%s)

status=0
in_root sh -c "cd '$build_in_root' && xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' \
  nice -n 10 ctest --output-on-failure -j '$jobs' --timeout 600" |
  tee "$root_dir$build_in_root.ctest.log" || status=$?
done_at=$(date +%s)

echo
echo "check-vtk91: summary"
echo "  VTK:     libvtk9-dev $vtk_version (root $root_dir)"
echo "  setup:   $((prepared - start)) s, build: $((built - prepared)) s, tests: $((done_at - built)) s"
echo "  tests:   $(grep -E '^[0-9]+% tests passed' "$root_dir$build_in_root.ctest.log" || echo 'no result')"
grep -A1000 -E '^The following tests FAILED' "$root_dir$build_in_root.ctest.log" | sed 's/^/  /' || true
exit "$status"
