#!/usr/bin/env bash
# A tool's --replay-page on a real run, short settings: every .glb checked by numbers against
# the run's own files (check_replay_glb.py: joint centres, elbow angles, the driven body where
# the hands are) and by the Khronos glTF-Validator (validate.sh: no error; exit 77, skipped,
# when npm is missing, after the numeric checks have passed).
# usage: replay_run_test.sh EMUSIM_TASK INVERSE_DYNAMICS MODELS_DIR VALIDATOR_SRC NODE_DIR WORK WHAT
#   WHAT: handwheel | spartan_payload | hubble_module_extraction (emusim_task, the rigid unsuited
#   and compliant suited conditions, no settling) | inverse_dynamics (the sample reach motion, --suit)
set -euo pipefail
task_tool=$1 id_tool=$2 models=$3 validator=$4 node_dir=$5 work=$6 what=$7
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
glbs=()
if [[ "$what" == inverse_dynamics ]]; then
  "$id_tool" --urdf "$models/astronaut/astronaut.urdf" --kinematics "$models/samples/reach_cycles_synthetic.mot" \
    --output "$work/reach.sto" --suit --replay-page > "$work/id.log"
  grep -q "^wrote: $work/reach_replay.glb$" "$work/id.log" || { cat "$work/id.log"; echo "FAIL: no wrote: line for the .glb"; exit 1; }
  /usr/bin/python3 "$here/check_replay_glb.py" "$work/reach_replay.glb" --mot "$models/samples/reach_cycles_synthetic.mot" --suited yes
  cp "$work/reach_replay.glb" "$work/suited_replay.glb"
  glbs+=("$work/suited_replay.glb")
  # Written again over its own file (the signature in asset.generator), refused over a stranger's.
  "$id_tool" --urdf "$models/astronaut/astronaut.urdf" --kinematics "$models/samples/reach_cycles_synthetic.mot" \
    --output "$work/reach.sto" --replay-page > /dev/null
  /usr/bin/python3 "$here/check_replay_glb.py" "$work/reach_replay.glb" --mot "$models/samples/reach_cycles_synthetic.mot" --suited no
  glbs+=("$work/reach_replay.glb")
  echo "not a replay" > "$work/stranger_replay.glb"
  if "$id_tool" --urdf "$models/astronaut/astronaut.urdf" --kinematics "$models/samples/reach_cycles_synthetic.mot" \
      --output "$work/stranger.sto" --replay-page > /dev/null 2> "$work/stranger.err"; then
    echo "FAIL: inverse_dynamics replaced a .glb it did not write"; exit 1
  fi
  grep -q "stranger_replay.glb" "$work/stranger.err" || { echo "FAIL: the refusal does not name the file: $(cat "$work/stranger.err")"; exit 1; }
  [[ ! -e "$work/stranger.sto" ]] || { echo "FAIL: the refused run wrote its .sto"; exit 1; }
else
  # No settling after the motion: the replay is what is tested, not the ring-down.
  awk -F, 'BEGIN { OFS = "," } $1 == "settle_duration" { $2 = "0" } { print }' "$models/tasks/$what.csv" > "$work/$what.csv"
  conditions=rigid_unsuited,compliant_suited
  "$task_tool" --task "$work/$what.csv" --output "$work/out" --conditions "$conditions" --no-figures --jobs 2 \
    --replay-page > "$work/task.log"
  for c in ${conditions//,/ }; do
    grep -q "^wrote: $work/out/$c/replay.glb$" "$work/task.log" || { cat "$work/task.log"; echo "FAIL: no wrote: line for $c"; exit 1; }
    suited=no
    [[ "$c" == *_suited ]] && suited=yes
    /usr/bin/python3 "$here/check_replay_glb.py" "$work/out/$c/replay.glb" --mot "$work/out/$c/coordinates.mot" \
      --suited "$suited" --stick "$work/out/$c/stick_points.csv" --task "$work/$what.csv"
    glbs+=("$work/out/$c/replay.glb")
  done
fi
bash "$here/validate.sh" "$validator" "$node_dir" "${glbs[@]}"
echo "replay_run_test $what: passed"
