#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs every package Bezmesh needs on Debian bookworm. Idempotent: packages already
# present are skipped, and apt-get update runs only when something is missing.
set -euo pipefail

packages=(
  cmake g++ make
  clang libclang-rt-14-dev
  paraview-dev python3-paraview python3-dev
  openmpi-bin libopenmpi-dev
  libeigen3-dev libnlopt-cxx-dev
  libgtest-dev libbenchmark-dev libgmp-dev
  xvfb xauth libgl1-mesa-dri
  libglew-dev libutfcpp-dev liblz4-dev libdouble-conversion-dev libtiff-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
