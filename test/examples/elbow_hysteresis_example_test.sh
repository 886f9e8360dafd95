#!/usr/bin/env bash
# Runs the elbow_hysteresis_test example, checks its files, cross-checks its torques against
# hysteresis_trace on the same angles (the standalone model, no Simbody) to 1e-6 N m,
# and draws its figures.
# usage: elbow_hysteresis_example_test.sh EXAMPLE TOOL PLOT_SCRIPT SCRATCH_DIR
set -euo pipefail
example=$1 tool=$2 plot=$3 dir=$4
rm -rf "$dir"
"$example" --output-dir "$dir"
for f in elbow_trace.csv everett_surface.csv interface_t60.csv; do
  [[ -s "$dir/$f" ]] || { echo "FAIL: $f missing"; exit 1; }
done
[[ "$(head -1 "$dir/elbow_trace.csv")" == "time_s,angle_deg,torque_Nm" ]]
# The Figure 4.2 instant: history min angle, 74, 45 with the input rising through ~64 deg.
awk -F, 'NR == 1 { next } { tp[NR - 2] = $2; n++ }
  END { ok = n == 3 && tp[0] == 0 && (tp[1] - 74) ^ 2 < 1e-12 && (tp[2] - 45) ^ 2 < 1e-12
        if (!ok) print "FAIL: interface at t = 60 s is not (0, 74, 45) deg"; exit !ok }' "$dir/interface_t60.csv"
"$tool" --joint elbow --initial ascending --input "$dir/elbow_trace.csv" --output "$dir/retrace.csv"
paste -d, "$dir/elbow_trace.csv" <(grep -v '^#' "$dir/retrace.csv") | awk -F, 'NR > 1 {
    d = $3 - $5; if (d < 0) d = -d; if (d > max) max = d; if ($2 != $4) bad = 1 }
  END { printf "max |Simbody run - hysteresis_trace| = %.3g N m over %d rows\n", max, NR - 1;
        exit (bad || max > 1e-6) }'
/usr/bin/python3 "$plot" "$dir"
for f in figure_4_1_elbow_hysteresis.png figure_4_2_everett_surface.png; do
  [[ "$(head -c 4 "$dir/$f" | tail -c 3)" == "PNG" ]] || { echo "FAIL: $f is not a PNG"; exit 1; }
done
# Hardening (issue 10): a run that fails leaves no output folder (it used to be created
# first), and an elbow loop spanning almost no angle is an error line, not a segfault.
mkdir -p "$dir/badmodels/emu"
printf 'angle_deg,torque_increasing_Nm,torque_decreasing_Nm\n0,0,0\n1e-10,1,0.5\n2e-10,2,2\n' > "$dir/badmodels/emu/elbow.csv"
set +e
EMUSIM_MODELS_DIR="$dir/badmodels" "$example" --output-dir "$dir/failed_run" > /dev/null 2> "$dir/failed_run.stderr"
rc=$?
set -e
[[ $rc -eq 1 ]] || { echo "FAIL: a tiny-range elbow loop exited $rc (expected 1)"; exit 1; }
grep -q "^error: .*too short for a grid" "$dir/failed_run.stderr" || { echo "FAIL: stderr: $(cat "$dir/failed_run.stderr")"; exit 1; }
[[ ! -e "$dir/failed_run" ]] || { echo "FAIL: the failed run created its output folder"; exit 1; }
# Issue 19: a trace that cannot be written leaves no output folder; an existing trace outside
# DIR is not overwritten; DIR, now holding this test's figures, is not replaced.
set +e
"$example" --output-dir "$dir/t2" --output "$dir/no_such_folder/trace.csv" > /dev/null 2> "$dir/t2.stderr"; rc_missing=$?
echo "my trace" > "$dir/mine.csv"
"$example" --output-dir "$dir/t3" --output "$dir/mine.csv" > /dev/null 2> "$dir/t3.stderr"; rc_mine=$?
"$example" --output-dir "$dir" > /dev/null 2> "$dir/rerun.stderr"; rc_rerun=$?
set -e
[[ $rc_missing -eq 1 && ! -e "$dir/t2" && ! -e "$dir/no_such_folder" ]] || { echo "FAIL: unwritable trace: exit $rc_missing, $(ls "$dir")"; exit 1; }
[[ $rc_mine -eq 1 && "$(cat "$dir/mine.csv")" == "my trace" && ! -e "$dir/t3" ]] || { echo "FAIL: existing trace: $(cat "$dir/t3.stderr")"; exit 1; }
grep -q "does not overwrite a file outside" "$dir/t3.stderr" || { echo "FAIL: existing trace: $(cat "$dir/t3.stderr")"; exit 1; }
[[ $rc_rerun -eq 1 ]] && grep -q "which elbow_hysteresis_test did not write" "$dir/rerun.stderr" ||
  { echo "FAIL: rerun over the figures: exit $rc_rerun, $(cat "$dir/rerun.stderr")"; exit 1; }
[[ -s "$dir/figure_4_1_elbow_hysteresis.png" ]] || { echo "FAIL: the refused rerun removed a figure"; exit 1; }
echo "elbow hysteresis example passed"
