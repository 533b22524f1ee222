#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian 12 packages sketch3d needs to build and test. Skips apt entirely when
# every package is already installed (dpkg -s), so a warm machine starts at once.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config ccache git ca-certificates file
  clang libclang-rt-14-dev clang-format clang-tidy
  # libraries
  libvtk9-dev libvtk9-qt-dev qtbase5-dev nlohmann-json3-dev libtbb-dev libhidapi-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # reference engines for validation and benchmarks, and their data
  libcgal-dev libcgal-demo libgmp-dev libmpfr-dev libboost-dev libeigen3-dev libembree-dev
  # GUI tests under a virtual X server (with a font for the widgets)
  xvfb xauth fonts-dejavu-core
)

missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#packages[@]} Debian packages present"
  exit 0
fi
echo "deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
