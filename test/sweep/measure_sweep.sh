#!/usr/bin/env bash
# Throughput of the local engine on 1 and 2 threads, and the sweep's own overhead per run: the
# same sweep (8 runs x 4 conditions of the Spartan payload, payload mass and path distance
# varied) run with --jobs 1 and --jobs 2, alternately twice, in one session (the faster of each). Overhead: the sweep's own steps as the
# tool times them in the --jobs 1 run (prepare, reading the manifest and task files, writing the
# run folders, collect) per run, relative to a run's own time (scene + simulation + inverse
# dynamics, each run's timing.csv); also the whole wall time minus the runs' own, which on a
# shared machine carries its noise. The same sweep with condition_files,no separates the sweep's
# bookkeeping from writing the runs' time series (the files emusim_task writes too). Prints the
# figures; fails if 2 jobs give under 1.8x or the bookkeeping is 5 % of a run or more. Labelled long (about a minute on 2 idle cores).
# Usage: measure_sweep.sh EMUSIM_SWEEP WORK_DIR
set -euo pipefail
sweep=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
cat > "$work/measure.csv" <<'CSV'
parameter,value,unit,source
task,spartan_payload,-,measurement: the Spartan payload task
grid:payload_mass,1000 1200 1400 1600,kg,measurement
grid:path_distance,0.2 0.25,m,measurement
CSV
sed 's/^task,/condition_files,no,-,measurement: summaries only\ntask,/' "$work/measure.csv" > "$work/summaries.csv"
wall() {  # jobs folder [sweep file] -> seconds
  local t0 t1
  t0=$(date +%s.%N)
  "$sweep" --sweep "${3:-$work/measure.csv}" --output "$2" --jobs "$1" > "$2.log"
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
# Alternately twice, the faster of each: the other sessions' load on the shared cores comes and goes.
w1=$(wall 1 "$work/j1")
w2=$(wall 2 "$work/j2")
w1b=$(wall 1 "$work/j1b")
w2b=$(wall 2 "$work/j2b")
cmp "$work/j1/sweep.csv" "$work/j1b/sweep.csv" && cmp "$work/j2/sweep.csv" "$work/j2b/sweep.csv"
echo "walls: --jobs 1 $w1 s, $w1b s; --jobs 2 $w2 s, $w2b s"
w1=$(echo "if ($w1b < $w1) $w1b else $w1" | bc)
w2=$(echo "if ($w2b < $w2) $w2b else $w2" | bc)
ws=$(wall 1 "$work/s1" "$work/summaries.csv")
cmp "$work/j1/sweep.csv" "$work/j2/sweep.csv"
cmp "$work/j1/sweep.csv" "$work/s1/sweep.csv"
/usr/bin/python3 - "$work/s1" "$ws" "0" <<'PY'
import csv, glob, re, sys
folder, w1 = sys.argv[1], float(sys.argv[2])
log = open(folder + ".log").read()
steps = [float(x) for x in re.findall(r"\(([0-9.]+) s\)", log)]
steps += [float(x) for x in re.findall(r"([0-9.]+) s reading|([0-9.]+) s writing", log) for x in x if x]
steps += [float(x) for x in re.findall(r"sweep.csv in ([0-9.]+) s", log)]
own = sum(float(r["scene_s"]) + float(r["simulation_s"]) + float(r["inverse_dynamics_s"])
          for p in glob.glob(folder + "/runs/*/timing.csv") for r in csv.DictReader(open(p)))
n = len(glob.glob(folder + "/runs/*/timing.csv"))
ok = sum(steps) < 0.05 * own
print(f"condition_files,no: the sweep's own steps {sum(steps):.3f} s = {sum(steps) / n:.4f} s per run = "
      f"{100 * sum(steps) / own:.2f} % of a run ({own / n:.3f} s)")
sys.exit(0 if ok else 1)
PY
/usr/bin/python3 - "$work/j1" "$w1" "$w2" <<'PY'
import csv, glob, re, sys
folder, w1, w2 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
log = open(folder + ".log").read()
steps = [float(x) for x in re.findall(r"\(([0-9.]+) s\)", log)]  # prepare
steps += [float(x) for x in re.findall(r"([0-9.]+) s reading|([0-9.]+) s writing", log) for x in x if x]
steps += [float(x) for x in re.findall(r"sweep.csv in ([0-9.]+) s", log)]
own = 0.0
runs = glob.glob(folder + "/runs/*/timing.csv")
for path in runs:
    for r in csv.DictReader(open(path)):
        own += float(r["scene_s"]) + float(r["simulation_s"]) + float(r["inverse_dynamics_s"])
n = len(runs)
overhead = sum(steps) / n
per_run = own / n
speedup = w1 / w2
print(f"{n} runs x 4 conditions: --jobs 1 {w1:.2f} s, --jobs 2 {w2:.2f} s wall: throughput x{speedup:.2f}")
print(f"a run's own time {per_run:.3f} s; the sweep's own steps {sum(steps):.3f} s = {overhead:.4f} s per run = "
      f"{100 * overhead / per_run:.2f} % of a run")
print(f"whole wall - the runs' own: {(w1 - own) / n:.4f} s per run = {100 * (w1 - own) / own:.2f} % (process start, "
      f"model loading outside the scene timer, and the machine's noise)")
sys.exit(0 if speedup >= 1.8 else 1)
PY
