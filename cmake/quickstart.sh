#!/usr/bin/env bash
# emusim quick start: installs missing Debian 12 packages, builds in Release, then
#   run   - runs the main job: the Spartan payload study (thesis sections 3.3.2 and 4.2), four
#           conditions, into results/spartan_payload/, with each condition's 3D replay page
#   test  - runs the whole CTest suite
#   install PREFIX - builds what an install needs (the libraries, every program and script, the
#           Python package; no tests) and installs into PREFIX. A PREFIX that does not exist yet is filled beside it
#           and renamed into place when complete, so a failed install leaves no PREFIX at all; into
#           an existing PREFIX (/usr/local, say) the install starts only when every file is built.
# Environment: EMUSIM_BUILD_DIR (default ./build), EMUSIM_WERROR=ON|OFF (default OFF).
set -euo pipefail
mode=${1:-}
if [[ "$mode" != run && "$mode" != test && "$mode" != install ]] || [[ "$mode" == install && $# -ne 2 ]]; then
  echo "usage: bash cmake/quickstart.sh run|test|install PREFIX" >&2
  exit 2
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root/cmake/install_packages.sh"
emusim_install_missing "${emusim_base_packages[@]}"
# Before configuring: the Python package is built only when CMake finds pybind11.
if [[ "$mode" != run ]]; then emusim_install_missing "${emusim_python_packages[@]}"; fi
# The replay page's browser tests and video: chromium and ffmpeg (npm and node come with the machine).
if [[ "$mode" == test ]]; then emusim_install_missing "${emusim_replay_packages[@]}"; fi
build=${EMUSIM_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DEMUSIM_WERROR="${EMUSIM_WERROR:-OFF}"
if [[ "$mode" == run ]]; then
  # Only what the main job needs: the study program and the libraries under it (no tests).
  cmake --build "$build" -j"$(nproc)" --target spartan_payload
  "$build/bin/spartan_payload" --output "$root/results/spartan_payload" --replay-page
elif [[ "$mode" == install ]]; then
  prefix=$(realpath -m "$2")
  cmake --build "$build" -j"$(nproc)" --target emusim_install_set
  if [[ -e "$prefix" ]]; then
    cmake --install "$build" --prefix "$prefix"
  else
    staging="$prefix.partial-$$"
    trap 'rm -rf "$staging"' EXIT
    cmake --install "$build" --prefix "$staging"
    mv -T "$staging" "$prefix"
    trap - EXIT
  fi
  echo "installed emusim into $prefix (programs in $prefix/bin; CMake package: -DCMAKE_PREFIX_PATH=$prefix)"
else
  emusim_install_missing "${emusim_test_packages[@]}"
  cmake --build "$build" -j"$(nproc)"
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
fi
