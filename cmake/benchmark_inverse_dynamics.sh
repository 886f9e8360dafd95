#!/usr/bin/env bash
# emusim inverse_dynamics against a DART-based tool doing the same job (issue 12, README):
# installs DART 6 if missing, builds both tools and the input generator, writes the 20000-frame
# motion of the 31-coordinate astronaut (93 columns: value, _speed, _acceleration; smooth
# sinusoids inside the joint limits, deterministic), checks that the two tools' torques agree,
# then times them alternately and prints each median wall time and the ratio emusim/DART.
#
#   bash cmake/benchmark_inverse_dynamics.sh [RUNS]          (RUNS alternations, default 5)
#
# Environment: EMUSIM_BUILD_DIR (default ./build); EMUSIM_BENCH_FRAMES (default 20000);
# EMUSIM_BENCH_FORMAT csv|mot (default csv); EMUSIM_BENCH_BASELINE: a second inverse_dynamics
# binary (e.g. one built from an older commit) timed in the same alternation, for before/after.
set -euo pipefail
runs=${1:-5}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root/cmake/install_packages.sh"
emusim_install_missing "${emusim_base_packages[@]}" libdart-dev libdart-utils-urdf-dev
build=${EMUSIM_BUILD_DIR:-$root/build}
frames=${EMUSIM_BENCH_FRAMES:-20000}
format=${EMUSIM_BENCH_FORMAT:-csv}
baseline=${EMUSIM_BENCH_BASELINE:-}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target inverse_dynamics dart_inverse_dynamics generate_kinematics

urdf=$root/models/astronaut/astronaut.urdf
work=$build/bench_inverse_dynamics
mkdir -p "$work"
motion=$work/motion_${frames}.$format
"$build/bin/generate_kinematics" --urdf "$urdf" --frames "$frames" --output "$motion"

emusim_run() { "${2:-$build/bin/inverse_dynamics}" --urdf "$urdf" --kinematics "$motion" --output "$1"; }
dart_run() { "$build/bin/dart_inverse_dynamics" --urdf "$urdf" --kinematics "$motion" --output "$1" 2>/dev/null; }

# Wall time of one command, in seconds.
seconds() {
  local start end
  start=$(date +%s.%N)
  "$@"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", b - a }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# The two tools must compute the same torques (same URDF, same motion): largest difference
# over every frame and coordinate, matched by column label.
emusim_run "$work/emusim.sto"
dart_run "$work/dart.sto"
awk -F'\t' '
  FNR == 1 { body = 0; r = 0 }
  body == 1 && FILENAME == ARGV[1] { for (i = 1; i <= NF; ++i) col[$i] = i; body = 2; next }
  body == 1 { for (i = 1; i <= NF; ++i) lab[i] = $i; n = NF; body = 2; next }
  body == 2 && FILENAME == ARGV[1] { ++r; for (i = 1; i <= NF; ++i) d[r, i] = $i; next }
  body == 2 { ++r; rows = r
              for (i = 2; i <= n; ++i) { e = d[r, col[lab[i]]] - $i; if (e < 0) e = -e; if (e > worst) worst = e
                                         p = $i < 0 ? -$i : $i; if (p > peak) peak = p }
              next }
  $0 == "endheader" { body = 1 }
  END { printf "agreement: max |emusim - DART| = %.3g N m over %d frames x %d coordinates (peak |torque| %.4g N m)\n", worst, rows, n - 1, peak
        if (!(rows > 0 && worst <= 1e-6 * peak)) { print "benchmark: the two tools disagree" > "/dev/stderr"; exit 1 } }
' "$work/dart.sto" "$work/emusim.sto"

echo "benchmark: $frames frames, $format, $runs alternations on $(nproc) cores ($(uname -m))"
: >"$work/emusim.times"; : >"$work/dart.times"; : >"$work/baseline.times"
for ((i = 1; i <= runs; ++i)); do
  seconds emusim_run "$work/emusim.sto" >>"$work/emusim.times"
  seconds dart_run "$work/dart.sto" >>"$work/dart.times"
  [[ -z "$baseline" ]] || seconds emusim_run "$work/baseline.sto" "$baseline" >>"$work/baseline.times"
done
e=$(median <"$work/emusim.times"); d=$(median <"$work/dart.times")
echo "emusim inverse_dynamics: median $e s (runs: $(tr '\n' ' ' <"$work/emusim.times"))"
echo "DART comparator:         median $d s (runs: $(tr '\n' ' ' <"$work/dart.times"))"
awk -v e="$e" -v d="$d" 'BEGIN { printf "ratio emusim/DART: %.2f\n", e / d }'
if [[ -n "$baseline" ]]; then
  b=$(median <"$work/baseline.times")
  echo "baseline $baseline: median $b s (runs: $(tr '\n' ' ' <"$work/baseline.times"))"
  awk -v b="$b" -v d="$d" 'BEGIN { printf "ratio baseline/DART: %.2f\n", b / d }'
fi
