#!/usr/bin/env bash
# emusim_sweep through a real Slurm cluster (one node, this machine; slurm_cluster.sh starts it
# from Debian's slurm-wlm and munge and stops it at the end, also on failure):
#   0. a bad --partition: one error line, and DIR is not written at all;
#   1. a 24-run sweep with the local engine;
#   2. the same sweep with --engine slurm (job array, 4 runs per array task) in a folder whose
#      name has a '%', a '%a' and a backslash: its collected sweep.csv equals the local one byte
#      for byte, and each array task's log is DIR/slurm/<jobid>_<index>.out;
#   3. the same sweep submitted with --no-wait, cancelled (scancel) once a few runs are complete,
#      then rerun with --engine slurm: only the missing runs run, and the CSV is again the same;
#   4. a submission held in the queue while a second one completes the sweep: released, its
#      tasks still run the chunks they were given (each submission has its own chunks file).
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

# The logs of job $2 under $1/slurm: one per array task 0..$3-1, <job>_<index>.out, each the
# task's own output (emusim_sweep --runs ends with "runs A-B: ..."), and no other of that job.
check_logs() {
  local dir=$1 job=$2 tasks=$3 k n
  for ((k = 0; k < tasks; k++)); do
    grep -q "^runs [0-9]*-[0-9]*: " "$dir/slurm/${job}_$k.out" || {
      echo "no task log ${job}_$k.out in $dir/slurm: $(ls "$dir/slurm")"; exit 1; }
  done
  n=$(find "$dir/slurm" -maxdepth 1 -name "${job}_*.out" | wc -l)
  (( n == tasks )) || { echo "$n logs of job $job in $dir/slurm, expected $tasks"; exit 1; }
  [[ ! -e "$dir/slurm/%A_%a.out" ]] || { echo "a literal %A_%a.out in $dir/slurm: patterns were off"; exit 1; }
}
job_of() { sed -n 's/.*Slurm job \([0-9]*\):.*/\1/p' "$1" | head -1; }

# A bad option is an error before anything is written: DIR is not even prepared.
if "$sweep_tool" --sweep "$work/sweep.csv" --output "$work/bad" --engine slurm --partition 'gpu;rm' 2> "$work/bad.err"; then
  echo "a bad partition was accepted"; exit 1
fi
grep -qx "error: slurm engine: a partition name has letters, digits and _ - . , only, got 'gpu;rm'" "$work/bad.err"
[[ ! -e "$work/bad" ]] || { echo "a bad partition left files: $(find "$work/bad")"; exit 1; }

"$sweep_tool" --sweep "$work/sweep.csv" --output "$work/local" --jobs 2 > "$work/local.log"
test -s "$work/local/sweep.csv"

# '%a' would be expanded and a backslash (any, in an --output pattern) turns all patterns off
# and is stripped: neither may reach sbatch's pattern.
odd="$work/slurm 100%a \\ back"
"$sweep_tool" --sweep "$work/sweep.csv" --output "$odd" --engine slurm --runs-per-task 4 > "$work/slurm.log"
cat "$work/slurm.log"
grep -q "Slurm job [0-9]*: 6 array tasks" "$work/slurm.log"
cmp "$work/local/sweep.csv" "$odd/sweep.csv"
check_logs "$odd" "$(job_of "$work/slurm.log")" 6
echo "slurm engine: sweep.csv equals the local engine's; one log per array task in a folder with '%' and '\\'"

# Kill midway: submit without waiting, one array task at a time (so the cancel lands with most
# runs still to go, however fast the machine), cancel once 3 runs are complete. The folder's
# name has a space, a quote and a '%' (paths reach sbatch and the script quoted).
killed="$work/killed 50% o'k"
"$sweep_tool" --sweep "$work/sweep.csv" --output "$killed" --engine slurm --runs-per-task 1 --max-running 1 --no-wait > "$work/killed.log"
job=$(job_of "$work/killed.log")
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
# The resubmission's logs, by job and index, in the folder with the '%' (Slurm writes them).
resumed_tasks=$(sed -n 's/.*Slurm job [0-9]*: \([0-9]*\) array tasks.*/\1/p' "$work/resumed.log")
check_logs "$killed" "$(job_of "$work/resumed.log")" "$resumed_tasks"
# Each submission its own chunks: the cancelled one's 24 single runs are as submitted.
[[ "$(wc -l < "$killed/slurm/chunks-1.txt")" == 24 && "$(sed -n 24p "$killed/slurm/chunks-1.txt")" == 23-23 ]]
[[ "$(wc -l < "$killed/slurm/chunks-2.txt")" == "$resumed_tasks" ]]
grep -q "/slurm/chunks-1.txt'" "$killed/slurm/array-1.sh"
echo "slurm engine: resumed after scancel, sweep.csv equals the local engine's"

# Resubmit while an array is queued: hold the first (one task at a time, so at most its first
# task starts before the hold), complete the sweep with a second submission of other chunks,
# release the first. Its tasks must still read their own runs (now complete: skipped); with
# one chunks file for both, its later tasks read past the end of the second's: --runs ''.
sed 's|^grid:path_duration,.*|grid:path_duration,10,s,one value: 6 runs|' "$work/sweep.csv" > "$work/small.csv"
queued=$work/queued
"$sweep_tool" --sweep "$work/small.csv" --output "$queued" --engine slurm --max-running 1 --no-wait > "$work/queued.log"
first=$(job_of "$work/queued.log")
# hold/release exit 1 when a task has already finished ("Job has already finished"); the
# held tasks are checked instead.
scontrol hold "$first" || true
squeue -h -j "$first" -t PD -o %r | grep -q JobHeld || { echo "job $first was not held"; exit 1; }
for _ in $(seq 300); do [[ -z "$(squeue -h -t R,CG -j "$first" 2> /dev/null)" ]] && break; sleep 0.2; done
"$sweep_tool" --sweep "$work/small.csv" --output "$queued" --engine slurm --runs-per-task 3 > "$work/queued2.log"
cat "$work/queued2.log"
scontrol release "$first" || true
for _ in $(seq 600); do [[ -z "$(squeue -h -j "$first" 2> /dev/null)" ]] && break; sleep 0.2; done
check_logs "$queued" "$first" 6
for k in 0 1 2 3 4 5; do
  grep -q "^runs $k-$k: " "$queued/slurm/${first}_$k.out" || {
    echo "task $k of the held job did not run run $k:"; cat "$queued/slurm/${first}_$k.out"; exit 1; }
done
echo "slurm engine: a queued array kept its chunks across a resubmission"
