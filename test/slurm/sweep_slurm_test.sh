#!/usr/bin/env bash
# emusim_sweep through a real Slurm cluster (one node, this machine; slurm_cluster.sh starts it
# from Debian's slurm-wlm and munge and stops it at the end, also on failure):
#   1. a 24-run sweep with the local engine;
#   2. the same sweep with --engine slurm (job array, 4 runs per array task): its collected
#      sweep.csv equals the local one byte for byte;
#   3. the same sweep submitted with --no-wait, cancelled (scancel) once a few runs are complete,
#      then rerun with --engine slurm: only the missing runs run, and the CSV is again the same.
# Usage: sweep_slurm_test.sh EMUSIM_SWEEP WORK_DIR   (needs root: the daemons run as root)
set -euo pipefail
sweep_tool=$1 work=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cluster=$work/cluster
trap 'bash "$here/slurm_cluster.sh" stop "$cluster"' EXIT
eval "$(bash "$here/slurm_cluster.sh" start "$cluster")"

# 24 runs: payload mass x path duration on the Spartan task, rigid unsuited (about 0.3 s a run).
cat > "$work/sweep.csv" <<'SWEEP'
# The Slurm engine's end-to-end test sweep (test/slurm/sweep_slurm_test.sh): small and fast.
parameter,value,unit,source
task,spartan_payload,-,the shipped Spartan task
conditions,rigid_unsuited,-,one condition keeps the test short
condition_files,no,-,summaries only: the tidy CSV is what is compared
grid:payload_mass,600:200:1600,kg,test values around the thesis's 1200 kg
grid:path_duration,8 10 12 14,s,test values around the thesis's 10 s
SWEEP

"$sweep_tool" --sweep "$work/sweep.csv" --output "$work/local" --jobs 2 > "$work/local.log"
test -s "$work/local/sweep.csv"

"$sweep_tool" --sweep "$work/sweep.csv" --output "$work/slurm" --engine slurm --runs-per-task 4 > "$work/slurm.log"
cat "$work/slurm.log"
grep -q "Slurm job [0-9]*: 6 array tasks" "$work/slurm.log"
cmp "$work/local/sweep.csv" "$work/slurm/sweep.csv"
echo "slurm engine: sweep.csv equals the local engine's"

# Kill midway: submit without waiting, one array task at a time (so the cancel lands with most
# runs still to go, however fast the machine), cancel once 3 runs are complete. The folder's
# name has a space, a quote and a '%' (paths reach sbatch and the script quoted).
killed="$work/killed 50% o'k"
"$sweep_tool" --sweep "$work/sweep.csv" --output "$killed" --engine slurm --runs-per-task 1 --max-running 1 --no-wait > "$work/killed.log"
job=$(sed -n 's/.*Slurm job \([0-9]*\).*/\1/p' "$work/killed.log" | head -1)
[[ -n "$job" ]] || { echo "no job id in: $(cat "$work/killed.log")"; exit 1; }
complete() { find "$killed/runs" -name DONE 2> /dev/null | wc -l; }
for _ in $(seq 600); do (( $(complete) >= 3 )) && break; sleep 0.1; done
scancel "$job"
for _ in $(seq 300); do [[ -z "$(squeue -h -j "$job" 2> /dev/null)" ]] && break; sleep 0.2; done
done_before=$(complete)
echo "cancelled job $job with $done_before of 24 runs complete"
(( done_before >= 3 && done_before < 24 )) || { echo "the cancel came too late or too early ($done_before runs)"; exit 1; }
"$sweep_tool" --sweep "$work/sweep.csv" --output "$killed" --engine slurm --runs-per-task 2 > "$work/resumed.log"
cat "$work/resumed.log"
grep -q "($done_before complete, skipped)" "$work/resumed.log"
cmp "$work/local/sweep.csv" "$killed/sweep.csv"
ls "$killed/slurm/"*_*.out > /dev/null  # the array tasks' logs landed in the folder with the '%' 
echo "slurm engine: resumed after scancel, sweep.csv equals the local engine's"
