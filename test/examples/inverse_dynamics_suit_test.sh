#!/usr/bin/env bash
# inverse_dynamics --suit on a motion made by the Spartan task itself (its recorded .mot, rigid
# suited): the suit moments, power and work it reports equal what the task's suit joints applied
# along the same angles (suit_joints.csv). Then bad input: one error line, exit 1, nothing written.
# Usage: inverse_dynamics_suit_test.sh EMUSIM_TASK INVERSE_DYNAMICS MODELS_DIR SCRIPT_DIR WORK_DIR
set -euo pipefail
task=$1 id=$2 models=$3 scripts=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
urdf=$models/astronaut/astronaut.urdf

"$task" --task spartan_payload --conditions rigid_suited --output "$work/task" --no-figures > "$work/task.log"
mot=$work/task/rigid_suited/coordinates.mot
"$id" --urdf "$urdf" --kinematics "$mot" --output "$work/id.sto" --suit
test -s "$work/id.sto"; test -s "$work/id_suit_cost.csv"
# Tolerances. Moment: the damping c * thetadot (c = 10 N m s/rad) on the spline's speed, which at
# the record's ends differs from the integrator's by up to ~1e-5 rad/s (observed 1.4e-4 N m at
# t = 0; elsewhere far less); 1e-3 N m. Power: the same speed error times the torque, observed
# 2e-5 W; 2e-4 W. Work: the trapezoid over 10 ms frames against the integrator's exact integral,
# observed 3.6e-5 J over 13 J; 2e-4 J.
/usr/bin/python3 "$scripts/compare_suit_moments.py" "$models/emu/suit.csv" "$work/task/rigid_suited/suit_joints.csv" \
  "$work/id.sto" 1e-3 2e-4 2e-4
# The summary's total suit work equals the task's (checks.csv column 11), same 2e-4 J reason.
awk -F, -v ref="$(awk -F, 'NR == 2 { print $11 }' "$work/task/checks.csv")" '
  $1 == "total" { d = $8 - ref; if (d < 0) d = -d; print "total suit work " $8 " J, task " ref " J"; found = 1; exit (d > 2e-4) }
  END { if (!found) exit 1 }' "$work/id_suit_cost.csv"
# What the suit costs at the elbows is positive and is what the suit absorbs there, to the
# joint work's discretization (2e-3 J over 13 J: the net moment's work also carries the arm's
# own dynamics, which the suit does not change in a rigid pull at 10 ms frames).
awk -F, '$1 == "r_elbow_flexion" { d = $7 - $8; if (d < 0) d = -d; print "r_elbow net suit cost " $7 " J, suit work " $8 " J"; exit !($7 > 1 && d < 2e-3) }' "$work/id_suit_cost.csv"

bad() {  # expected-message-fragment, then the arguments
  local expect=$1; shift
  rm -f "$work/bad.sto" "$work/bad_suit_cost.csv"
  set +e
  "$id" "$@" --output "$work/bad.sto" > /dev/null 2> "$work/bad.err"
  local rc=$?
  set -e
  if [[ $rc -eq 0 ]] || [[ $(wc -l < "$work/bad.err") -ne 1 ]] || ! grep -q -- "$expect" "$work/bad.err" \
     || [[ -e "$work/bad.sto" || -e "$work/bad_suit_cost.csv" ]]; then
    echo "bad input not rejected as expected ($*): exit $rc"; cat "$work/bad.err"; exit 1
  fi
}
# A motion whose legs break the pelvis weld (the left knee 5 degrees off): not a motion of both
# feet in the restraint.
awk -F'\t' -v OFS='\t' 'seen && !label { for (i = 1; i <= NF; ++i) if ($i == "l_knee_flexion") k = i; label = 1; print; next }
  /^endheader/ { seen = 1 } seen && label { $k += 5 } { print }' "$mot" > "$work/broken.mot"
bad "does not keep both feet in the foot restraint" --urdf "$urdf" --kinematics "$work/broken.mot" --suit
bad "--feet expects both or right" --urdf "$urdf" --kinematics "$mot" --feet left
bad "--summary needs --suit" --urdf "$urdf" --kinematics "$mot" --summary "$work/bad_suit_cost.csv"
# Two coordinates missing: both are named in the one error line.
cut -f1-3,5-27,29- "$mot" | sed 's/^nColumns=32$/nColumns=30/' > "$work/missing.mot"
bad "r_ankle_flexion" --urdf "$urdf" --kinematics "$work/missing.mot"
bad "l_ankle_flexion" --urdf "$urdf" --kinematics "$work/missing.mot"
# A suit file naming a coordinate the model lacks (beside copies of the loops it names).
mkdir -p "$work/emu" && cp "$models"/emu/*.csv "$work/emu/"
sed 's/^r_elbow,r_elbow_flexion,/r_elbow,r_elbow_flexon,/' "$models/emu/suit.csv" > "$work/emu/suit_bad.csv"
bad "no coordinate 'r_elbow_flexon'" --urdf "$urdf" --kinematics "$mot" --suit-joints "$work/emu/suit_bad.csv"
# Degrees read as radians (issue 18): the header says inDegrees=no over values in degrees. Landed
# main costed it at 2.75e6 J of suit work; now the range check names the first joint, frame and
# value, and the likely cause.
sed 's/^inDegrees=yes/inDegrees=no/' "$mot" > "$work/deg_as_rad.mot"
bad "likely cause: degrees read as radians" --urdf "$urdf" --kinematics "$work/deg_as_rad.mot" --suit
grep -q "at frame 0 (t = 0 s) is [0-9][0-9]* deg, outside its range" "$work/bad.err" || { cat "$work/bad.err"; exit 1; }
# A hyperextended elbow (-20 deg, 15 deg past the stop allowance) in the middle of the motion.
awk -F'\t' -v OFS='\t' 'seen && !label { for (i = 1; i <= NF; ++i) if ($i == "r_elbow_flexion") k = i; label = 1; print; next }
  /^endheader/ { seen = 1 } seen && label && ++n == 500 { $k = -20 } { print }' "$mot" > "$work/hyper.mot"
bad "coordinate 'r_elbow_flexion' at frame 499" --urdf "$urdf" --kinematics "$work/hyper.mot"
grep -q "is -20 deg, outside its range \[0, 150\] deg + 5 deg stop allowance" "$work/bad.err" || { cat "$work/bad.err"; exit 1; }
# ... which a wider allowance, given explicitly, lets through (the spline's kink aside).
"$id" --urdf "$urdf" --kinematics "$work/hyper.mot" --output "$work/hyper.sto" --feet right --range-allowance 25 > /dev/null
test -s "$work/hyper.sto"
bad "--range-allowance: '100' is not in .0, 90." --urdf "$urdf" --kinematics "$mot" --range-allowance 100
# Outputs never overwrite an input or a file the tool did not write (issue 19): the recording
# as --output or --summary, or a user's file of the summary's name, are refused and unchanged.
cp "$mot" "$work/recording.mot" && sum_before=$(md5sum < "$work/recording.mot")
refused() {  # expected-message-fragment, then the arguments
  local expect=$1; shift
  set +e; "$id" "$@" > /dev/null 2> "$work/refused.err"; local rc=$?; set -e
  [[ $rc -ne 0 ]] && grep -q -- "$expect" "$work/refused.err" || { echo "not refused ($*): exit $rc"; cat "$work/refused.err"; exit 1; }
}
refused "--output $work/recording.mot is the input of --kinematics" --urdf "$urdf" --kinematics "$work/recording.mot" --output "$work/recording.mot"
refused "--summary $work/recording.mot is the input of --kinematics" --urdf "$urdf" --kinematics "$work/recording.mot" \
  --output "$work/r.sto" --suit --summary "$work/recording.mot"
echo "my notes" > "$work/mine_suit_cost.csv"
refused "--summary $work/mine_suit_cost.csv exists and was not written by this tool" --urdf "$urdf" --kinematics "$mot" \
  --output "$work/mine.sto" --suit
[[ "$(md5sum < "$work/recording.mot")" == "$sum_before" && "$(cat "$work/mine_suit_cost.csv")" == "my notes" && ! -e "$work/mine.sto" ]] ||
  { echo "a refused output changed a file"; exit 1; }
# One file under two names ("x" and "./x") is still one file.
bad "--summary and --output name the same file" --urdf "$urdf" --kinematics "$mot" --suit --summary "$work/./bad.sto"
# Its own earlier output is replaced.
"$id" --urdf "$urdf" --kinematics "$mot" --output "$work/id.sto" --suit
# The frame limit: the 1001-frame motion against --max-frames 1000, named with the numbers.
bad "1001 frames, more than --max-frames 1000" --urdf "$urdf" --kinematics "$mot" --max-frames 1000
echo "inverse_dynamics --suit: suit moments agree with the task's, bad input rejected, outputs protected"
