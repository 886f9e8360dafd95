#!/usr/bin/env bash
# emusim_sweep's local engine end to end on a small sweep (6 runs x 2 conditions, 2 s paths):
#  1. --jobs 2 and --jobs 1 give the same sweep.csv, byte for byte, and each run's condition files
#     equal those of emusim_task run on the same task file alone;
#  2. an unreachable grasp is a failed run with its one-line error, and the sweep goes on;
#  3. killed (SIGKILL) after its first run markers and rerun, the sweep skips the complete runs,
#     runs only the others, and ends with the uninterrupted sweep's sweep.csv;
#  4. the cluster hooks: --prepare runs nothing, --runs A-B runs only those, --collect marks the
#     rest missing;
#  5. a changed sweep file in an existing folder is an error;
#  6. the exit status: 3 when the sweep completed with failed runs (the unreachable grasps), with
#     the count on stderr; --runs exits 0 with failed runs; --collect 3 with missing ones;
#  7. the Slurm engine's pending list (a stand-in sbatch): only the runs that are not complete;
#  8. the console summary against sweep.csv, and the progress's last line.
# Usage: sweep_engine_test.sh EMUSIM_SWEEP EMUSIM_TASK WORK_DIR
set -euo pipefail
sweep=$1 task=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cat > "$work/small.csv" <<'CSV'
parameter,value,unit,source
task,spartan_payload,-,test: the Spartan payload
conditions,rigid_suited compliant_unsuited,-,test: one suited and one compliant condition
grid:grasp_offset_x,-0.1 0 0.3,m,test: 0.3 m forward is beyond the rigid reach
grid:payload_mass,1000 1200,kg,test
grid:path_duration,2,s,test: a short path keeps the test quick
CSV

# expect STATUS LOG COMMAND...: stdout and stderr into LOG, the exit status required.
expect() {
  local want=$1 log=$2 got=0
  shift 2
  "$@" > "$log" 2>&1 || got=$?
  [ "$got" = "$want" ] || { echo "FAIL: $* exited $got, expected $want: $(tail -3 "$log")"; exit 1; }
}
folders() { find "$1/runs" -mindepth 1 -maxdepth 1 -type d | wc -l; }  # not the runs' lock files

# 6. two runs fail by design: the sweep completes, exit 3, the count on stderr
expect 3 "$work/j2.log" "$sweep" --sweep "$work/small.csv" --output "$work/j2" --jobs 2
expect 3 "$work/j1.log" "$sweep" --sweep "$work/small.csv" --output "$work/j1" --jobs 1
grep -q "^2 of 6 runs failed: see $work/j2/sweep.csv$" "$work/j2.log"
cmp "$work/j1/sweep.csv" "$work/j2/sweep.csv"
cmp "$work/j1/headline.csv" "$work/j2/headline.csv"
grep -q "0 skipped (complete), 6 ran, 2 of them failed" "$work/j2.log"
# The console summary equals sweep.csv by ConsoleTable's rule (the failed runs not in the work
# and torque columns); the progress, off a terminal, ends with every simulation done.
/usr/bin/python3 "$(dirname "$0")/../examples/check_console_summary.py" sweep "$work/j2.log" "$work/j2"
grep -q "^emusim_sweep: \([0-9]*\)/\1 simulations, 100 %" "$work/j2.log"
test "$(folders "$work/j2")" = 6

# 1. each complete run equals emusim_task on its task file
for id in r0000 r0003; do
  "$task" --task "$work/j2/tasks/$id.csv" --output "$work/task_$id" --conditions rigid_suited,compliant_unsuited \
    --jobs 1 --no-figures > /dev/null
  for c in rigid_suited compliant_unsuited; do
    for f in coordinates.mot inverse_dynamics.sto cumulative_work.csv stick_points.csv; do
      cmp "$work/task_$id/$c/$f" "$work/j2/runs/$id/$c/$f"
    done
  done
done

# 2. the unreachable grasp (x = 0.3 m, runs r0004 and r0005): rigid failed with its error,
# compliant ran; every other row ok
for id in r0004 r0005; do
  grep -q "^failed: rigid_suited: .*unreachable target" "$work/j2/runs/$id/DONE"
  grep -q "^$id,0.3,.*,rigid_suited,failed,.*unreachable target" "$work/j2/sweep.csv"
  grep -q "^$id,0.3,.*,compliant_unsuited,ok,," "$work/j2/sweep.csv"
done
test "$(grep -c ',failed,' "$work/j2/sweep.csv")" = 2
test "$(awk -F, 'NR > 1 && $6 != "ok" && $6 != "failed"' "$work/j2/sweep.csv" | wc -l)" = 0

# 3. kill after two run markers, rerun
"$sweep" --sweep "$work/small.csv" --output "$work/killed" --jobs 1 > "$work/killed1.log" &
pid=$!
for _ in $(seq 600); do
  n=$( (ls "$work"/killed/runs/*/DONE 2> /dev/null || true) | wc -l)
  [ "$n" -ge 2 ] && break
  sleep 0.1
done
kill -9 "$pid" 2> /dev/null || true
wait "$pid" 2> /dev/null || true
done_before=$(ls "$work"/killed/runs/*/DONE | wc -l)
complete_before=$(grep -l '^ok' "$work"/killed/runs/*/DONE | wc -l)
test "$done_before" -lt 6
expect 3 "$work/killed2.log" "$sweep" --sweep "$work/small.csv" --output "$work/killed" --jobs 2
grep -q "resuming in" "$work/killed2.log"
grep -q "$complete_before skipped (complete), $((6 - complete_before)) ran" "$work/killed2.log"
cmp "$work/j2/sweep.csv" "$work/killed/sweep.csv"
test -z "$(ls -d "$work"/killed/runs/*.tmp-* 2> /dev/null)"  # the killed run's half-built folder is gone
echo "killed after $done_before run markers ($complete_before complete); the rerun skipped $complete_before"

# 4. the cluster hooks
expect 0 "$work/prepare.log" "$sweep" --sweep "$work/small.csv" --output "$work/hooks" --prepare
grep -q "6 runs x 2 conditions, prepared in" "$work/prepare.log"
test "$(folders "$work/hooks")" = 0; test -f "$work/hooks/manifest.csv"
expect 0 "$work/runs12.log" "$sweep" --output "$work/hooks" --runs 1-2 --jobs 2
test "$(folders "$work/hooks")" = 2
expect 3 "$work/collect1.log" "$sweep" --collect "$work/hooks"
grep -q "collected 6 runs (2 ok, 0 failed, 4 missing, 0 damaged)" "$work/collect1.log"
grep -q "^  run r0000 missing: runs/r0000 does not exist$" "$work/collect1.log"
grep -q "^4 of 6 runs are not ok (0 failed, 4 missing, 0 damaged): see $work/hooks/sweep.csv$" "$work/collect1.log"
expect 0 "$work/runs05.log" "$sweep" --output "$work/hooks" --runs 0-5 --jobs 2  # failed runs: still 0
grep -q "2 skipped (complete), 4 ran, 2 of them failed" "$work/runs05.log"
expect 3 "$work/collect2.log" "$sweep" --collect "$work/hooks"
grep -q "^2 of 6 runs failed: see $work/hooks/sweep.csv$" "$work/collect2.log"
cmp "$work/j2/sweep.csv" "$work/hooks/sweep.csv"
# A run written by another emusim version (its summary.csv in an older format, before the angle and
# active/passive work columns, or its DONE without the file list) is not complete: collect counts
# it damaged, the next run redoes it, and the table is whole again (no two formats in one table).
old=$(grep -l '^ok' "$work"/hooks/runs/*/DONE | head -1)
old_id=$(basename "$(dirname "$old")")
sed -i '1s/,initial_angle_deg,final_angle_deg,active_work_J,passive_work_J$//' "$(dirname "$old")/summary.csv"
expect 3 "$work/collect3.log" "$sweep" --collect "$work/hooks"
grep -q "(3 ok, 2 failed, 0 missing, 1 damaged)" "$work/collect3.log"
grep -q "^  run $old_id damaged: summary.csv is [0-9]* bytes, DONE says [0-9]*$" "$work/collect3.log"
expect 0 "$work/runs05b.log" "$sweep" --output "$work/hooks" --runs 0-5 --jobs 2
grep -q "3 skipped (complete), 3 ran, 2 of them failed" "$work/runs05b.log"
grep -q "^  run $old_id was damaged (summary.csv is" "$work/runs05b.log"
printf 'ok\n' > "$old"  # main's marker: no file list
expect 3 "$work/collect4.log" "$sweep" --collect "$work/hooks"
grep -q "^  run $old_id damaged: DONE lists no files (written by an older emusim_sweep, or by hand)$" "$work/collect4.log"
expect 0 "$work/runs05c.log" "$sweep" --output "$work/hooks" --runs 0-5 --jobs 2
expect 3 "$work/collect5.log" "$sweep" --collect "$work/hooks"
cmp "$work/j2/sweep.csv" "$work/hooks/sweep.csv"
if "$sweep" --output "$work/hooks" --runs 4-9 2> "$work/range.err"; then exit 1; fi
grep -q "outside its runs 0-5" "$work/range.err"
if "$sweep" --output "$work/nothing" --runs 0-1 2> "$work/nothing.err"; then exit 1; fi
grep -q "is not a prepared sweep folder" "$work/nothing.err"

# 5. another sweep file in the same folder
sed 's/1000 1200/1000 1300/' "$work/small.csv" > "$work/changed.csv"
if "$sweep" --sweep "$work/changed.csv" --output "$work/j2" 2> "$work/changed.err"; then exit 1; fi
grep -q "was prepared from a different sweep file" "$work/changed.err"
# 7. the Slurm engine submits exactly the runs that are not complete: in j2 the two failed ones
# (r0004, r0005), through a stand-in sbatch on the PATH that records its arguments and prints a
# job id (the real cluster is test/slurm's; this is the pending list alone).
mkdir -p "$work/fakebin"
cat > "$work/fakebin/sbatch" <<'SH'
#!/usr/bin/env bash
printf '%s\n' "$@" > "$(dirname "$0")/sbatch.args"
echo 4242
SH
chmod +x "$work/fakebin/sbatch"
expect 0 "$work/slurm.log" env PATH="$work/fakebin:$PATH" "$sweep" --sweep "$work/small.csv" --output "$work/j2" --engine slurm --no-wait
[ "$(cat "$work/j2/slurm/chunks-1.txt")" = "$(printf '4-4\n5-5')" ] ||
  { echo "FAIL: the Slurm engine submitted $(tr '\n' ' ' < "$work/j2/slurm/chunks-1.txt"), not the failed runs 4 and 5"; exit 1; }
grep -q "^--array=0-1$" "$work/fakebin/sbatch.args"
echo "sweep engine: all checks passed"
