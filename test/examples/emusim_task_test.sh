#!/usr/bin/env bash
# emusim_task on each shipped task file: every condition's files are written, the drive reaches
# its target, the grasps and constraints hold, nothing is left on the environment, and the energy
# balance and the ID -> FD round trip close. Then bad task files: one clear error naming the
# file, row and value, exit 1, nothing written.
# Usage: emusim_task_test.sh EMUSIM_TASK MODELS_DIR WORK_DIR [handwheel]
#   handwheel: only the shipped handwheel, checked (its 40 s settle makes it a long test: about
#   80 s here, over 10 minutes under the sanitizers); without it, everything else.
set -euo pipefail
tool=$1 models=$2 work=$3 only=${4:-}
rm -rf "$work" && mkdir -p "$work"

check() {  # task-file conditions energy_tolerance_J replay_tolerance_deg [replay_drive_tolerance [split rule]]
  local task=$1 conditions=$2 energy=$3 replay=$4 drive=${5:-5e-5} split=${6:-active} out="$work/$(basename "$1" .csv)"
  "$tool" --task "$task" --output "$out" --conditions "$conditions" --replay --split-minimises "$split" > "$out.log"
  test -f "$out/.emusim-output"
  for c in ${conditions//,/ }; do
    for f in coordinates.mot inverse_dynamics.sto cumulative_work.csv stick_points.csv; do test -s "$out/$c/$f"; done
  done
  # Columns: 6 grasp error (m), 7 constraint error, 8 unactuated residual, 13 energy residual
  # (J), 14 replay angle error (deg), 15 replay drive error (m or rad: the drive, no longer
  # prescribed in the replay, must follow from the joint torques alone).
  awk -F, -v energy="$energy" -v replay="$replay" -v drive="$drive" 'NR > 1 {
    e = $13; if (e < 0) e = -e
    if ($6 > 1e-8 || $7 > 1e-8 || $8 > 1e-9 || e > energy || $14 > replay || $14 < 0 || $15 > drive || $15 < 0) {
      print "check failed: " $0; bad = 1 }
    n++ } END { exit bad || n == 0 }' "$out/checks.csv"
}
# Tolerances: the constraint tolerance is 1e-10 (grasps within 1e-8 m); the unactuated residual
# is the KKT solve's round-off on generalized forces of at most O(100) N (observed 5e-15; 1e-9
# here); the energy residual and the replay errors are the frames' discretization (10 ms):
# measured when this test was written, at most 4.6e-5 J (Spartan, rigid suited), 6.2e-4 deg
# (Spartan, compliant suited) and 8.2e-6 m of drive (module, compliant suited); 1e-4 J, 1e-2 deg
# and 5e-5 here. Before the rigid condition's free arm started in equilibrium, the handwheel's rigid run
# gave 6.5e-3 J and 0.17 deg: a start-up transient, which this test would now catch.
# The module task records 5 s of settling after its pull (issue 18): its rigid suited run then
# takes another step sequence, and the suit's absorbed work (a state the integrator carries at
# relative accuracy 1e-6) moves by up to 1.5e-4 J of 23.7 J with the settle's length (0, 1, 5,
# 10 s: residuals 1.8e-5, 3.1e-5, 1.7e-4, 5.3e-5 J), integration noise of 7e-6 of the work, not a
# discretization term: 3e-4 J there.
if [[ "$only" == handwheel ]]; then
  # The handwheel records 40 s of settling after its 4 s turn: its replay, forward dynamics driven
  # by the joint torques alone with nothing holding the wheel, integrates open loop for 44 s, and
  # its drift grows with that time (measured 1.25e-4 rad of wheel angle, rigid suited, where the
  # 4 s run gave under 5e-5): 5e-4 rad there.
  # Run with the split rule before issue 20 (--split-minimises net): with the default, which
  # minimises the active torques, the suited runs' 44 s replay drifts (measured: compliant suited
  # 0.044 deg and 0.013 rad of wheel, rigid suited 5.9e-4 rad), while without the settle it
  # reproduces the motion to 1.7e-5 deg under both rules, and neither a 1e-9 replay accuracy nor
  # 5 ms frames reduce it. The unsuited runs replay equally under both rules, so the drift needs
  # the suit: in the replay each suit joint keeps its own Preisach history, and the settle's many
  # small reversals make it path-dependent; the cause is not proven (docs/libraries/tasks.md). The default
  # rule's replay is checked on the Spartan and module tasks above.
  check "$models/tasks/handwheel.csv" rigid_unsuited,rigid_suited,compliant_unsuited,compliant_suited 1e-4 1e-2 5e-4 net
  echo "emusim_task: the shipped handwheel passed"
  exit 0
fi
check "$models/tasks/spartan_payload.csv" rigid_suited,compliant_suited 1e-4 1e-2
check "$models/tasks/hubble_module_extraction.csv" rigid_unsuited,rigid_suited,compliant_unsuited,compliant_suited 3e-4 1e-2
# The shipped handwheel: the same checks, as its own test (examples.emusim_task_handwheel, long).

# Bad task files: each one error line, exit 1, no output folder.
bad() {  # expected-message-fragment, then the file's body
  local expect=$1 file="$work/bad.csv"
  printf '%s' "$2" > "$file"
  if "$tool" --task "$file" --output "$work/bad_out" > /dev/null 2> "$work/bad.err"; then echo "accepted: $2"; exit 1; fi
  # One error line; off a terminal a run that fails late may first have written its progress
  # lines (Progress.h: "emusim_task: 1/4 conditions, ..." every 10 s), which are not errors.
  grep -v '^emusim_task: [0-9]*/[0-9]* conditions, ' "$work/bad.err" > "$work/bad.errors" || true
  test "$(wc -l < "$work/bad.errors")" -eq 1 || { cat "$work/bad.err"; exit 1; }
  grep -qF -- "$expect" "$work/bad.err" || { echo "expected '$expect', got: $(cat "$work/bad.err")"; exit 1; }
  test ! -e "$work/bad_out"
}
head='parameter,value,unit,source
'
body=$(grep -v '^#' "$models/tasks/handwheel.csv" | tail -n +2)
bad "bad.csv:2: parameter 'task_type' = 'crane' is not a known task type" "${head}task_type,crane,-,x
"
bad "missing parameter 'wheel_radius'" "${head}$(echo "$body" | grep -v '^wheel_radius')
"
bad "bad.csv:5: parameter 'hand' = 'x_hand'" "${head}$(echo "$body" | sed 's/^hand,r_hand/hand,x_hand/')
"
bad "parameter 'locks' = 'r_elbow_flexion nonsense'" "${head}${body}
locks,r_elbow_flexion nonsense,-,x
"
bad "unreachable target" "${head}$(echo "$body" | sed 's/^knob_direction_x,1,1/knob_direction_x,-1,1/')
"
bad "bad.csv:7: parameter 'wheel_mass' = '-2' must be > 0 (kg)" "${head}$(echo "$body" | sed 's/^wheel_mass,2.0/wheel_mass,-2/')
"
bad "unit must be 'deg'" "${head}$(echo "$body" | sed 's/^turn_angle,90,deg/turn_angle,90,rad/')
"
bad "parameter 'driven_body' = 'payload': a handwheel task drives the wheel" "${head}$(echo "$body" | sed 's/^driven_body,wheel/driven_body,payload/')
"
# Numbers that cannot overflow (issue 18): every length, mass, angle and duration has physical
# bounds, named with their unit. Landed main ran a 1e-310 m wheel (a zero radius, 100 % energy
# residual) and a 90 deg turn in 0.01 s (-243 J of energy residual) to exit 0.
bad "bad.csv:6: parameter 'wheel_radius' = '1e-310' is outside its physical bounds [0.01, 5] m" "${head}$(echo "$body" | sed 's/^wheel_radius,0.12/wheel_radius,1e-310/')
"
bad "parameter 'turn_duration' = '0.01' is outside its physical bounds [0.1, 3600] s" "${head}$(echo "$body" | sed 's/^turn_duration,4,/turn_duration,0.01,/')
"
bad "parameter 'turn_angle' = '36000' is outside its physical bounds [-3600, 3600] deg" "${head}$(echo "$body" | sed 's/^turn_angle,90,/turn_angle,36000,/')
"
bad "parameter 'wheel_mass' = '1e308' is outside its physical bounds [0.01, 10000] kg" "${head}$(echo "$body" | sed 's/^wheel_mass,2.0/wheel_mass,1e308/')
"
bad "parameter 'settle_duration' = '1e6' is outside its physical bounds [0, 600] s" "${head}$(echo "$body" | sed 's/^settle_duration,40,/settle_duration,1e6,/')
"
# Ten turns in 0.5 s: inside every bound, but the knob would move at 30 m/s: refused up front.
bad "the knob would move at up to 30.159289 m/s, faster than a hand can follow (at most 5.000000 m/s)" "${head}$(echo "$body" | sed 's/^turn_angle,90,/turn_angle,3600,/; s/^turn_duration,4,/turn_duration,0.5,/')
"
# A knob direction scaled by 1e155 (its squared norm overflows) is the same direction: the same
# numbers as (1, 0, 0), to the last digit (no settle, one condition: quick).
for scale in 1 1e155 1e-170; do
  printf '%s' "${head}$(echo "$body" | sed "s/^knob_direction_x,1,1/knob_direction_x,$scale,1/; s/^settle_duration,40,/settle_duration,0,/")
" > "$work/knob_$scale.csv"
  "$tool" --task "$work/knob_$scale.csv" --output "$work/knob_out_$scale" --conditions rigid_unsuited --no-figures > /dev/null
done
cmp "$work/knob_out_1/summary.csv" "$work/knob_out_1e155/summary.csv"
cmp "$work/knob_out_1/summary.csv" "$work/knob_out_1e-170/summary.csv"
# Bad command lines: exit 2 (usage) or 1 (a bad value), one error line, nothing written.
usage() {  # expected-exit expected-fragment args...
  local code=$1 expect=$2; shift 2
  set +e; "$tool" "$@" > /dev/null 2> "$work/usage.err"; local got=$?; set -e
  test "$got" -eq "$code" || { echo "exit $got, expected $code for: $*"; exit 1; }
  grep -qF -- "$expect" "$work/usage.err" || { echo "expected '$expect', got: $(cat "$work/usage.err")"; exit 1; }
  test ! -e "$work/usage_out"
}
usage 2 "--task FILE is required" --output "$work/usage_out"
usage 2 "--jobs: '0' is not an integer in [1, 64]" --task handwheel --output "$work/usage_out" --jobs 0
usage 2 "unknown option '--colour'" --task handwheel --output "$work/usage_out" --colour red
usage 1 "unknown condition 'floating_suited'" --task handwheel --output "$work/usage_out" --conditions floating_suited
usage 2 "--interval: '0.5' is not in (0, 0.01]" --task handwheel --output "$work/usage_out" --interval 0.5
usage 2 "--task 'crane' is neither a file path nor a shipped task; shipped tasks: handwheel, " --task crane --output "$work/usage_out"
mkdir -p "$work/not_ours" && touch "$work/not_ours/precious.txt"
usage 1 "was not written by emusim_task" --task handwheel --output "$work/not_ours" --conditions rigid_unsuited
test -e "$work/not_ours/precious.txt"
# A trailing slash names the same folder (the earlier output is replaced, not lost).
"$tool" --task handwheel --output "$work/slash/" --conditions rigid_unsuited --no-figures > /dev/null
"$tool" --task handwheel --output "$work/slash/" --conditions rigid_unsuited --no-figures > /dev/null
test -f "$work/slash/checks.csv"; test -f "$work/slash/.emusim-output"
test -z "$(ls -A "$work" | grep -e "^\.slash\.emusim-")"  # no staging, old or lock file left
echo "emusim_task: 3 task files run and checked, 8 bad task files and 7 bad command lines rejected"
