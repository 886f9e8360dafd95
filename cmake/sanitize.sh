#!/usr/bin/env bash
# emusim sanitizer lane and bounded fuzzing (docs/sanitizers-and-fuzzing.md).
#   asan  - the whole CTest suite built with g++ -fsanitize=address,undefined
#           (-fno-sanitize-recover=undefined) in build-asan/, run with leak checking
#   fuzz  - the libFuzzer targets of test/fuzz built with clang (fuzzer,address,undefined) in
#           build-fuzz/, each run for EMUSIM_FUZZ_SECONDS (default 30) from its seed corpus;
#           any crash, leak, timeout (EMUSIM_FUZZ_TIMEOUT s per input, default 20) or sanitizer
#           report fails the lane and leaves the input in build-fuzz/findings/<target>/
#   all   - both (what .ci/run runs after the normal suite)
# Installs missing Debian packages (clang, libFuzzer runtime) with apt-get, like quickstart.sh.
# A long campaign on one target: EMUSIM_FUZZ_SECONDS=3600 EMUSIM_FUZZ_ONLY=urdf bash cmake/sanitize.sh fuzz
set -euo pipefail
mode=${1:-all}
if [[ "$mode" != asan && "$mode" != fuzz && "$mode" != all ]]; then
  echo "usage: bash cmake/sanitize.sh asan|fuzz|all" >&2
  exit 2
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc)
source "$root/cmake/install_packages.sh"
emusim_install_missing "${emusim_base_packages[@]}" clang libclang-rt-14-dev
# Leaks inside third-party libraries only, each named and justified in the file.
export LSAN_OPTIONS="suppressions=$root/test/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=0"
sanitizers="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

if [[ "$mode" == asan || "$mode" == all ]]; then
  build=${EMUSIM_ASAN_BUILD_DIR:-$root/build-asan}
  start=$SECONDS
  # -O1: the sanitizers' usual level; -g1 for symbolized reports. No Python package: an
  # instrumented module would need the sanitizer runtime preloaded into an uninstrumented python3,
  # and the code under it is the libraries', which this lane tests through their own tests (the
  # Python tests report themselves skipped here).
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DEMUSIM_WERROR="${EMUSIM_WERROR:-OFF}" -DEMUSIM_TEST_TIME_SCALE=10 \
    -DEMUSIM_BUILD_PYTHON=OFF \
    -DCMAKE_CXX_COMPILER=g++ -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS="$sanitizers" \
    -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers"
  cmake --build "$build" -j"$jobs"
  # The long label (the sensitivity run, the shipped sweeps, the settle rule and the shipped
  # handwheel, minutes normally) is left out here: their code paths are those of the study
  # example, the sweep engine test, emusim_task_files and tasks_tests, which this lane runs. So is the slurm label: it tests Slurm's scheduling of the same runs, and the
  # sweep engine test covers their code.
  ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 -LE "long|slurm"
  echo "sanitize: asan lane passed in $((SECONDS - start)) s"
fi

if [[ "$mode" == fuzz || "$mode" == all ]]; then
  build=${EMUSIM_FUZZ_BUILD_DIR:-$root/build-fuzz}
  seconds=${EMUSIM_FUZZ_SECONDS:-30}
  start=$SECONDS
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DEMUSIM_FUZZ=ON -DEMUSIM_BUILD_EXAMPLES=OFF \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -DNDEBUG" \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
  cmake --build "$build" -j"$jobs" --target emusim_fuzz_targets
  failed=()
  for exe in "$build"/bin/fuzz_*; do
    target=${exe##*/fuzz_}
    [[ -n "${EMUSIM_FUZZ_ONLY:-}" && "$target" != "$EMUSIM_FUZZ_ONLY" ]] && continue
    corpus=$build/corpus/$target findings=$build/findings/$target
    mkdir -p "$corpus" "$findings"
    while read -r t path; do
      [[ "$t" == "$target" ]] && cp "$root/$path" "$corpus/seed_${path//\//_}"
    done < <(grep -v '^#' "$root/test/fuzz/seeds.txt")
    regressions=()
    [[ -d "$root/test/fuzz/regressions/$target" ]] && regressions=("$root/test/fuzz/regressions/$target")
    echo "sanitize: fuzzing $target for $seconds s"
    if ! "$exe" -max_total_time="$seconds" -timeout="${EMUSIM_FUZZ_TIMEOUT:-20}" -rss_limit_mb=2048 \
        -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" \
        "$corpus" "${regressions[@]}" > "$build/fuzz_$target.log" 2>&1; then
      tail -60 "$build/fuzz_$target.log"
      failed+=("$target")
    else
      grep -E "stat::number_of_executed_units|stat::new_units_added" "$build/fuzz_$target.log" | tr '\n' ' '
      echo
    fi
  done
  if ((${#failed[@]})); then
    echo "sanitize: fuzzing found problems in: ${failed[*]} (inputs in $build/findings/)" >&2
    exit 1
  fi
  echo "sanitize: fuzz lane passed in $((SECONDS - start)) s"
fi
