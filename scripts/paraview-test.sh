#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the sketch3d ParaView plugin (plugins/paraview) against Debian 12's ParaView 5.11 and
# runs its pvbatch tests, serial and on 2 MPI ranks. Prints "N passed, N failed" last and exits
# non-zero when a test fails.
#
# 1. Installs what is missing (dpkg -s first): paraview-dev with --no-install-recommends, and
#    python3-paraview's files WITHOUT installing the package (it conflicts with python3-vtk9,
#    which libvtk9-dev and the app need): `apt-get download` + `dpkg -x` into a private prefix.
# 2. Points CMake at a patched copy of ParaView's CMake config (the installed one checks that
#    python3-paraview's files exist under /usr): the copy names the private prefix for those
#    files and /usr for everything else. pvbatch finds ParaView's Python through PYTHONPATH.
#    Nothing under /usr is changed.
# 3. Configures and builds in build-paraview/ (or SKETCH_PV_BUILD; Ninja, -j2), then runs
#    tests/paraview/run.sh.
#
# Environment: SKETCH_PV_BUILD is the build directory (default build-paraview/);
# SKETCH_PV_CACHE (default /var/cache/sketch3d, or the build directory's .cache when not
# writable) holds the private prefix; SKETCH_CLI is sketch3d-cli (default build/app/sketch3d-cli,
# built when missing).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SKETCH_PV_BUILD:-${root}/build-paraview}"
cache="${SKETCH_PV_CACHE:-/var/cache/sketch3d}"
mkdir -p "${cache}" 2>/dev/null && [ -w "${cache}" ] || cache="${build}/.cache"
mkdir -p "${cache}" "${build}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
step_start=$(date +%s)
step() {
  local now
  now=$(date +%s)
  echo "paraview-test: $1 ($((now - step_start)) s)"
  step_start=${now}
}

# --- 1. packages -----------------------------------------------------------------------------
packages=(paraview-dev libqt5svg5-dev nlohmann-json3-dev libtbb-dev cmake ninja-build g++ xvfb
  xauth openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "paraview-test: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
pv_version="$(dpkg-query -W -f='${Version}' paraview-dev)"
prefix="${cache}/python3-paraview-${pv_version}"
if [ ! -f "${prefix}/.complete" ]; then
  rm -rf "${prefix}" && mkdir -p "${prefix}"
  (cd "${prefix}" && apt-get download "python3-paraview=${pv_version}" 2>/dev/null ||
    { "${sudo_cmd[@]}" apt-get update -q && apt-get download "python3-paraview=${pv_version}"; })
  dpkg -x "${prefix}"/python3-paraview_*.deb "${prefix}/root"
  rm -f "${prefix}"/python3-paraview_*.deb
  touch "${prefix}/.complete"
fi
private="${prefix}/root/usr"
step "packages ready"

# --- 2. ParaView's CMake config, pointed at the private prefix ---------------------------------
config="${prefix}/cmake/paraview-5.11"
if [ ! -f "${config}/.patched" ]; then
  rm -rf "${config}" && mkdir -p "$(dirname "${config}")"
  cp -r /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11 "${config}"
  # Imported targets: always the installed /usr prefix (not the copy's location) ...
  grep -rl '_realCurr STREQUAL _realOrig' "${config}" | xargs sed -i \
    -e 's/if(_realCurr STREQUAL _realOrig)/if(TRUE) # sketch3d: the installed prefix/'
  # ... except python3-paraview's files, which live in the private prefix.
  grep -rlE 'dist-packages|bin/pvpython|vtk/hierarchy|_vtk_module_import_prefix' "${config}" |
    xargs sed -i \
      -e "s|\${_IMPORT_PREFIX}/lib/python3/dist-packages|${private}/lib/python3/dist-packages|g" \
      -e "s|\${_IMPORT_PREFIX}/bin/pvpython|${private}/bin/pvpython|g" \
      -e "s|\${_vtk_module_import_prefix}/lib/x86_64-linux-gnu/vtk/hierarchy|${private}/lib/x86_64-linux-gnu/vtk/hierarchy|g" \
      -e "s|\${_vtk_module_import_prefix}|/usr|g"
  touch "${config}/.patched"
fi
step "CMake config ready"

# --- 3. build --------------------------------------------------------------------------------
if [ ! -f "${build}/build.ninja" ]; then
  cmake -S "${root}/plugins/paraview" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DParaView_DIR="${config}" >"${build}/configure.log" 2>&1 ||
    { tail -40 "${build}/configure.log"; echo "0 passed, 1 failed"; exit 1; }
fi
ninja -C "${build}" -j2 || { echo "0 passed, 1 failed"; exit 1; }
plugin="$(find "${build}" -name SketchPlugin.so -print -quit)"
step "plugin built: ${plugin}"

# --- 4. tests --------------------------------------------------------------------------------
cli="${SKETCH_CLI:-${root}/build/app/sketch3d-cli}"
if [ ! -x "${cli}" ]; then
  echo "paraview-test: building sketch3d-cli in build-pv-cli/ (the reference)"
  cmake -S "${root}" -B "${root}/build-pv-cli" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DSKETCH_BUILD_TESTS=OFF -DSKETCH_BUILD_BENCH=OFF -DSKETCH_BUILD_VALIDATION=OFF >/dev/null
  ninja -C "${root}/build-pv-cli" -j2 sketch3d-cli
  cli="${root}/build-pv-cli/app/sketch3d-cli"
fi
export SKETCH_PLUGIN="${plugin}" SKETCH_CLI="${cli}"
export PYTHONPATH="${private}/lib/python3/dist-packages${PYTHONPATH:+:${PYTHONPATH}}"
set +e
"${root}/tests/paraview/run.sh" "${build}/tests"
status=$?
step "tests done"
exit ${status}
