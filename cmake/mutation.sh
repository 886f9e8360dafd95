#!/usr/bin/env bash
# The mutation lane, on demand (not in CI): every mutant of test/mutation/mutants.txt applied
# to this source tree in turn, rebuilt in its own build folder (default build-mutation), its
# layer's tests run with stop-on-failure, then reverted; prints each verdict, the test that
# killed it and the score (docs/validation.md). About a minute or two per mutant on 2 cores.
# Usage: bash cmake/mutation.sh [--only ID,ID] [--check]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root/cmake/install_packages.sh"
emusim_install_missing "${emusim_base_packages[@]}"
exec /usr/bin/python3 "$root/test/mutation/run_mutants.py" "$root" "${EMUSIM_MUTATION_BUILD_DIR:-$root/build-mutation}" "$@"
