#!/usr/bin/env bash
# emusim quick start: installs missing Debian 12 packages, builds in Release, then
#   run   - runs the main job: the Spartan payload study (thesis sections 3.3.2 and 4.2), four
#           conditions, into results/spartan_payload/
#   test  - runs the whole CTest suite
# Environment: EMUSIM_BUILD_DIR (default ./build), EMUSIM_WERROR=ON|OFF (default OFF).
set -euo pipefail
mode=${1:-}
if [[ "$mode" != run && "$mode" != test ]]; then
  echo "usage: bash cmake/quickstart.sh run|test" >&2
  exit 2
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root/cmake/install_packages.sh"
emusim_install_missing "${emusim_base_packages[@]}"
build=${EMUSIM_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DEMUSIM_WERROR="${EMUSIM_WERROR:-OFF}"
if [[ "$mode" == run ]]; then
  # Only what the main job needs: the study program and the libraries under it (no tests).
  cmake --build "$build" -j"$(nproc)" --target spartan_payload
  "$build/bin/spartan_payload" --output "$root/results/spartan_payload"
else
  emusim_install_missing "${emusim_test_packages[@]}"
  cmake --build "$build" -j"$(nproc)"
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
fi
