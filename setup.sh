#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One command from a fresh Debian 12 clone to a running sketch3d or a passing test suite.
#   ./setup.sh run    install dependencies, build, open the bundled sample scan
#   ./setup.sh test   install dependencies, build, run every test (also the sanitizer build)
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-}
case "$mode" in run | test | build) ;; *)
  echo "usage: ./setup.sh run|test|build" >&2
  exit 2
  ;;
esac

bash scripts/deps.sh
jobs=${SKETCH_JOBS:-2}

# The tests use CGAL's mesh collection, shipped by libcgal-demo under /usr/share/doc. Images
# that drop /usr/share/doc at install time lose it: then take it from the package itself.
cgal_archive=${SKETCH_CGAL_DATA_ARCHIVE:-/usr/share/doc/libcgal-dev/data.tar.gz}
if [ ! -f "$cgal_archive" ]; then
  cache="$PWD/build/.cache/libcgal-demo"
  cgal_archive="$cache/usr/share/doc/libcgal-dev/data.tar.gz"
  if [ ! -f "$cgal_archive" ]; then
    echo "setup: $cgal_archive missing; extracting it from the libcgal-demo package"
    mkdir -p "$cache"
    (cd "$cache" && apt-get download libcgal-demo && dpkg -x libcgal-demo_*.deb .)
  fi
fi
data=(-DSKETCH_CGAL_DATA_ARCHIVE="$cgal_archive")

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${data[@]}"
cmake --build build -j "$jobs"

case "$mode" in
  run)
    exec bash scripts/run-sample.sh build
    ;;
  test)
    # libsketch's own tests with AddressSanitizer and UndefinedBehaviorSanitizer.
    cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKETCH_SANITIZE=ON \
      -DSKETCH_BUILD_APP=OFF -DSKETCH_BUILD_VALIDATION=OFF -DSKETCH_BUILD_BENCH=OFF "${data[@]}"
    cmake --build build-asan -j "$jobs"
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit
    # libFuzzer targets of the tablet layer (clang only), about 20 s in all.
    cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DSKETCH_BUILD_FUZZ=ON -DSKETCH_BUILD_APP=OFF -DSKETCH_BUILD_VALIDATION=OFF \
      -DSKETCH_BUILD_BENCH=OFF "${data[@]}"
    cmake --build build-fuzz -j "$jobs"
    ctest --test-dir build-fuzz --output-on-failure -L fuzz
    # The ParaView plugin: its own build against ParaView's VTK, pvbatch tests serial and MPI.
    SKETCH_CLI="$PWD/build/app/sketch3d-cli" bash scripts/paraview-test.sh
    # Everything else, last so its summary closes the run; the app tests need an X server.
    xvfb-run -a ctest --test-dir build --output-on-failure -j "$jobs" --timeout 900
    ;;
esac
