#!/usr/bin/env bash
# Run folders that prove themselves (DONE lists every file with its size and checksum, and the
# run's id and values), and sweep folders one process at a time:
#  1. a summary.csv cut short, copied from another run or deleted, a run folder copied from or
#     linked to another run: --collect counts it damaged with the reason (exit 3), the next run
#     redoes it and the table is the uninterrupted one again;
#  2. a one-at-a-time sweep whose variant lost its headline.csv or findings.csv: damaged, and
#     no robustness table (an earlier one is removed); redone, it is back;
#  3. a run folder that cannot be moved aside (immutable, or read-only when not root): the error
#     names the run folder and the OS error, the old folder stays, nothing is left behind;
#  4. two local sweeps on one folder: the second fails at once naming the lock, the first
#     completes; two --runs on one folder share the runs, each run done once.
# Usage: sweep_damaged_runs_test.sh EMUSIM_SWEEP WORK_DIR
set -euo pipefail
sweep=$1 work=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

# expect STATUS LOG COMMAND...: runs it, stdout+stderr into LOG, and requires the exit status.
expect() {
  local want=$1 log=$2 got=0
  shift 2
  "$@" > "$log" 2>&1 || got=$?
  [ "$got" = "$want" ] || fail "$* exited $got, expected $want: $(tail -3 "$log")"
}

cat > "$work/small.csv" <<'CSV'
parameter,value,unit,source
task,spartan_payload,-,test: the Spartan payload
conditions,rigid_unsuited,-,test: one condition keeps it quick
grid:payload_mass,1000 1200 1400,kg,test
grid:path_duration,2,s,test: a short path
CSV
expect 0 "$work/ref.log" "$sweep" --sweep "$work/small.csv" --output "$work/ref" --jobs 2
grep -q "collected 3 runs (3 ok, 0 failed, 0 missing, 0 damaged)" "$work/ref.log" || fail "ref: $(cat "$work/ref.log")"
grep -q "^run r0001$" "$work/ref/runs/r0001/DONE" && grep -q "^value payload_mass 1200$" "$work/ref/runs/r0001/DONE"
grep -q "^file [0-9]* [0-9a-f]\{16\} summary.csv$" "$work/ref/runs/r0001/DONE"
grep -q "^file [0-9]* [0-9a-f]\{16\} rigid_unsuited/coordinates.mot$" "$work/ref/runs/r0001/DONE"

# damage CASE COMMAND: applies the damage to a copy of ref, checks collect and resume.
damage() {
  local name=$1 reason=$2 d="$work/$1"
  shift 2
  rm -rf "$d" && cp -a "$work/ref" "$d"
  (cd "$d/runs" && eval "$*")
  expect 3 "$d.collect.log" "$sweep" --collect "$d"
  grep -q "^  run r0001 damaged: $reason" "$d.collect.log" || fail "$name: $(cat "$d.collect.log")"
  grep -q "(2 ok, 0 failed, 0 missing, 1 damaged)" "$d.collect.log" || fail "$name: $(cat "$d.collect.log")"
  grep -q "^1 of 3 runs are not ok (0 failed, 0 missing, 1 damaged): see $d/sweep.csv$" "$d.collect.log" || fail "$name: $(cat "$d.collect.log")"
  grep -q "^r0001,1200,2,rigid_unsuited,damaged,\"\\?$reason" "$d/sweep.csv" || fail "$name: sweep.csv: $(grep r0001 "$d/sweep.csv")"
  expect 0 "$d.resume.log" "$sweep" --sweep "$work/small.csv" --output "$d" --jobs 2
  grep -q "run r0001 was damaged ($reason" "$d.resume.log" || fail "$name resume: $(cat "$d.resume.log")"
  grep -q "2 skipped (complete), 1 ran, 0 of them failed" "$d.resume.log" || fail "$name resume: $(cat "$d.resume.log")"
  test ! -L "$d/runs/r0001"; test -d "$d/runs/r0001"
  cmp "$work/ref/sweep.csv" "$d/sweep.csv"
  echo "$name: damaged, redone"
}
size=$(stat -c %s "$work/ref/runs/r0001/summary.csv")
damage cut "summary.csv is [0-9]* bytes, DONE says $size" 'head -2 r0001/summary.csv > s && mv s r0001/summary.csv'
damage copied "summary.csv \(is [0-9]* bytes\|has checksum [0-9a-f]*\), DONE says" 'cp r0000/summary.csv r0001/summary.csv'
damage deleted "summary.csv is missing (DONE lists it)" 'rm r0001/summary.csv'
damage folder_copied "DONE is run r0000's (the folder was copied from another run)" 'rm -r r0001 && cp -a r0000 r0001'
damage linked "runs/r0001 is a symbolic link" 'rm -r r0001 && ln -s r0000 r0001'
cmp "$work/ref/runs/r0000/DONE" "$work/linked/runs/r0000/DONE"  # the link's target was not touched
damage older "DONE lists no files (written by an older emusim_sweep" 'echo ok > r0001/DONE'

# 2. one-at-a-time: headline.csv and findings.csv are part of the proof
sed 's/^path_duration,10.0,s,/path_duration,2,s,/' "$here/../../models/tasks/spartan_payload.csv" > "$work/base.csv"
grep -q "^path_duration,2,s," "$work/base.csv"
cat > "$work/oat.csv" <<'CSV'
parameter,value,unit,source
task,base.csv,-,test: the Spartan payload on a 2 s path
condition_files,no,-,test: summaries only
perturb:payload_mass,10,%,test
CSV
expect 0 "$work/oat.log" "$sweep" --sweep "$work/oat.csv" --output "$work/oat" --jobs 2
test -s "$work/oat/findings_robustness.csv"; test -s "$work/oat/runs/r0002/findings.csv"
cp "$work/oat/findings_robustness.csv" "$work/robustness.csv"
for f in headline.csv findings.csv; do
  rm "$work/oat/runs/r0002/$f"
  expect 3 "$work/oat.$f.log" "$sweep" --collect "$work/oat"
  grep -q "^  run r0002 damaged: $f is missing (DONE lists it)" "$work/oat.$f.log" || fail "$f: $(cat "$work/oat.$f.log")"
  test ! -e "$work/oat/findings_robustness.csv"; test ! -e "$work/oat/sensitivity.csv"
  expect 0 "$work/oat.$f.resume.log" "$sweep" --sweep "$work/oat.csv" --output "$work/oat" --jobs 2
  grep -q "2 skipped (complete), 1 ran" "$work/oat.$f.resume.log"
  cmp "$work/robustness.csv" "$work/oat/findings_robustness.csv"
done
echo "one-at-a-time: a lost headline or findings file is damaged and withholds robustness"

# 3. a run folder that cannot be moved aside
d="$work/stuck"
rm -rf "$d" && cp -a "$work/ref" "$d"
head -2 "$d/runs/r0001/summary.csv" > "$d/s" && mv "$d/s" "$d/runs/r0001/summary.csv"
if [ "$(id -u)" = 0 ]; then
  chattr +i "$d/runs/r0001" || fail "chattr +i is needed as root (the test's file system refuses it)"
  trap 'chattr -i "$work/stuck/runs/r0001" 2> /dev/null || true' EXIT
  oserr="Operation not permitted"
else
  chmod a-w "$d/runs/r0001"
  trap 'chmod u+w "$work/stuck/runs/r0001" 2> /dev/null || true' EXIT
  oserr="Permission denied"
fi
before=$(cat "$d/runs/r0001/summary.csv")
expect 1 "$d.log" "$sweep" --sweep "$work/small.csv" --output "$d" --jobs 1
grep -q "^error: run folder $d/runs/r0001 cannot be replaced: moving it aside failed ($oserr)$" "$d.log" || fail "stuck: $(cat "$d.log")"
test "$(cat "$d/runs/r0001/summary.csv")" = "$before"
test -z "$(ls -d "$d"/runs/*.tmp-* 2> /dev/null)" || fail "left behind: $(ls "$d/runs")"
if [ "$(id -u)" = 0 ]; then chattr -i "$d/runs/r0001"; else chmod u+w "$d/runs/r0001"; fi
expect 0 "$d.log" "$sweep" --sweep "$work/small.csv" --output "$d" --jobs 1
cmp "$work/ref/sweep.csv" "$d/sweep.csv"
echo "a run folder that cannot be replaced: named with the OS error, left as it was"

# 4. one folder, two processes: 12 runs on the task's own 10 s path (seconds on one thread), so
# the first is still running while the others try
sed -e 's/1000 1200 1400/1000:50:1550/' -e 's/^grid:path_duration,2,/grid:path_duration,10,/' "$work/small.csv" > "$work/six.csv"
"$sweep" --sweep "$work/six.csv" --output "$work/two" --jobs 1 > "$work/first.log" 2>&1 &
first=$!
for _ in $(seq 600); do
  [ -n "$(ls "$work"/two/runs/*/DONE 2> /dev/null)" ] && break
  sleep 0.1
done
[ -n "$(ls "$work"/two/runs/*/DONE 2> /dev/null)" ] || fail "the first sweep wrote no run"
t0=$(date +%s.%N)
expect 1 "$work/second.log" "$sweep" --sweep "$work/six.csv" --output "$work/two" --jobs 1
t1=$(date +%s.%N)
grep -q "^error: sweep folder $work/two is in use by another process (pid $first, lock file $work/two/.emusim-sweep.lock)" \
  "$work/second.log" || fail "second: $(cat "$work/second.log")"
[ "$(echo "$t1 - $t0 < 5" | bc)" = 1 ] || fail "the second sweep took $(echo "$t1 - $t0" | bc) s to fail"
expect 1 "$work/collect2.log" "$sweep" --collect "$work/two"
grep -q "is in use by another process" "$work/collect2.log"
expect 1 "$work/runs2.log" "$sweep" --output "$work/two" --runs 0-11
grep -q "is in use by another process" "$work/runs2.log"
wait "$first" || fail "the first sweep exited $?: $(tail -3 "$work/first.log")"
grep -q "0 skipped (complete), 12 ran, 0 of them failed" "$work/first.log"
grep -q "collected 12 runs (12 ok, 0 failed, 0 missing, 0 damaged)" "$work/first.log"
expect 0 "$work/prepare.log" "$sweep" --sweep "$work/six.csv" --output "$work/shared" --prepare
"$sweep" --output "$work/shared" --runs 0-11 --jobs 1 > "$work/a.log" 2>&1 &
a=$!
"$sweep" --output "$work/shared" --runs 0-11 --jobs 1 > "$work/b.log" 2>&1 || fail "b: $(cat "$work/b.log")"
wait "$a" || fail "a: $(cat "$work/a.log")"
ran() { sed -n 's/.* skipped (complete), \([0-9]*\) ran,.*/\1/p' "$1"; }
[ "$(( $(ran "$work/a.log") + $(ran "$work/b.log") ))" = 12 ] || fail "two --runs ran $(ran "$work/a.log") + $(ran "$work/b.log") runs: $(cat "$work/a.log" "$work/b.log")"
expect 0 "$work/shared.collect.log" "$sweep" --collect "$work/shared"
cmp "$work/two/sweep.csv" "$work/shared/sweep.csv"
echo "one folder: the second local sweep refused at once; two --runs shared the runs ($(ran "$work/a.log") + $(ran "$work/b.log"))"
echo "damaged runs and locks: all checks passed"
