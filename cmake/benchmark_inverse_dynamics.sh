#!/usr/bin/env bash
# emusim inverse_dynamics against a DART-based tool doing the same job (issue 12, docs/performance-inverse-dynamics.md):
# installs DART 6 if missing, builds both tools and the input generator, writes the 20000-frame
# motion of the 31-coordinate astronaut (93 columns: value, _speed, _acceleration; smooth
# sinusoids inside the joint limits, deterministic), checks that the two tools' torques agree,
# then times them alternately and prints each one's median wall and CPU time and the ratios
# emusim/DART.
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
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DEMUSIM_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target inverse_dynamics dart_inverse_dynamics generate_kinematics

urdf=$root/models/astronaut/astronaut.urdf
work=$build/bench_inverse_dynamics
mkdir -p "$work"
motion=$work/motion_${frames}.$format
"$build/bin/generate_kinematics" --urdf "$urdf" --frames "$frames" --output "$motion"

# --feet right: the URDF tree with its root welded, what the DART tool computes (the default,
# --feet both, adds the pelvis weld and the constrained solver). A baseline binary from before
# --feet existed computed the tree by default.
emusim_run() {
  if [[ -n "${2:-}" ]]; then "$2" --urdf "$urdf" --kinematics "$motion" --output "$1"
  else "$build/bin/inverse_dynamics" --urdf "$urdf" --kinematics "$motion" --output "$1" --feet right; fi
}
dart_run() { "$build/bin/dart_inverse_dynamics" --urdf "$urdf" --kinematics "$motion" --output "$1" 2>/dev/null; }

# Wall time and CPU time (user + system) of one command, in seconds: "wall cpu". The CPU time
# is the steadier figure where other jobs share the cores.
seconds() {
  local TIMEFORMAT='%R %U %S' t
  t=$( { time "$@" >/dev/null; } 2>&1 | tail -1)
  awk -v t="$t" 'BEGIN { split(t, f, " "); printf "%.3f %.3f\n", f[1], f[2] + f[3] }'
}
# Median of field $1 of the lines on stdin.
median() { awk -v f="$1" '{ print $f }' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# "median wall W s, median CPU C s (wall of each run: ...)" of a file of "wall cpu" lines.
summary() { echo "median wall $(median 1 <"$1") s, median CPU $(median 2 <"$1") s (wall of each run: $(awk '{ printf "%s ", $1 }' "$1"))"; }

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
echo "emusim inverse_dynamics: $(summary "$work/emusim.times")"
echo "DART comparator:         $(summary "$work/dart.times")"
ratio() { awk -v a="$(median "$3" <"$1")" -v b="$(median "$3" <"$2")" 'BEGIN { printf "%.2f", a / b }'; }
echo "ratio emusim/DART: $(ratio "$work/emusim.times" "$work/dart.times" 1) (wall), $(ratio "$work/emusim.times" "$work/dart.times" 2) (CPU)"
if [[ -n "$baseline" ]]; then
  echo "baseline $baseline: $(summary "$work/baseline.times")"
  echo "ratio baseline/DART: $(ratio "$work/baseline.times" "$work/dart.times" 1) (wall), $(ratio "$work/baseline.times" "$work/dart.times" 2) (CPU)"
fi
