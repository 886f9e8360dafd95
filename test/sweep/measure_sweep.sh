#!/usr/bin/env bash
# Throughput of the local engine on 1 and 2 threads, and the sweep's own overhead per run: the
# same sweep (8 runs x 4 conditions of the Spartan payload, payload mass and grasp height
# varied) run with --jobs 1 and --jobs 2 in one session. Overhead = (the --jobs 1 wall time -
# the runs' own scene + simulation + inverse-dynamics wall times, from each run's timing.csv) per
# run, relative to a run's own time. Prints the figures; fails if 2 jobs give under 1.8x or the
# overhead is 5 % of a run or more. Labelled long (about a minute on 2 idle cores).
# Usage: measure_sweep.sh EMUSIM_SWEEP WORK_DIR
set -euo pipefail
sweep=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
cat > "$work/measure.csv" <<'CSV'
parameter,value,unit,source
task,spartan_payload,-,measurement: the Spartan payload task
grid:payload_mass,1000 1200 1400 1600,kg,measurement
grid:grasp_offset_y,-0.05 0,m,measurement
CSV
wall() {  # jobs folder -> seconds
  local t0 t1
  t0=$(date +%s.%N)
  "$sweep" --sweep "$work/measure.csv" --output "$2" --jobs "$1" > "$2.log"
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
w1=$(wall 1 "$work/j1")
w2=$(wall 2 "$work/j2")
cmp "$work/j1/sweep.csv" "$work/j2/sweep.csv"
/usr/bin/python3 - "$work/j1" "$w1" "$w2" <<'PY'
import csv, glob, sys
folder, w1, w2 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
own = 0.0
runs = glob.glob(folder + "/runs/*/timing.csv")
for path in runs:
    for r in csv.DictReader(open(path)):
        own += float(r["scene_s"]) + float(r["simulation_s"]) + float(r["inverse_dynamics_s"])
n = len(runs)
overhead = (w1 - own) / n
per_run = own / n
speedup = w1 / w2
print(f"{n} runs x 4 conditions: --jobs 1 {w1:.2f} s, --jobs 2 {w2:.2f} s wall: throughput x{speedup:.2f}")
print(f"a run's own time {per_run:.3f} s; the sweep's overhead {overhead:.4f} s per run = {100 * overhead / per_run:.2f} % of a run")
sys.exit(0 if speedup >= 1.8 and overhead < 0.05 * per_run else 1)
PY
