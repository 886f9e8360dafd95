#!/usr/bin/env bash
# A tool's --replay-page on a real run, short settings: every .glb checked by numbers against
# the run's own files (check_replay_glb.py: joint centres, elbow angles, the driven body where
# the hands are) and by the Khronos glTF-Validator (validate.sh: no error; exit 77, skipped,
# when npm is missing, after the numeric checks have passed).
# usage: replay_run_test.sh TOOL MODELS_DIR VALIDATOR_SRC NODE_DIR WORK WHAT
#   WHAT: handwheel | spartan_payload | hubble_module_extraction (TOOL emusim_task, the rigid
#   unsuited and compliant suited conditions, no settling) | inverse_dynamics (TOOL
#   inverse_dynamics, the sample reach motion, --suit and without) | spartan_study (TOOL
#   spartan_payload, those two conditions, both starts)
set -euo pipefail
tool=$1 models=$2 validator=$3 node_dir=$4 work=$5 what=$6
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
glbs=()
if [[ "$what" == inverse_dynamics ]]; then
  "$tool" --urdf "$models/astronaut/astronaut.urdf" --kinematics "$models/samples/reach_cycles_synthetic.mot" \
    --output "$work/reach.sto" --suit --replay-page > "$work/id.log"
  grep -q "^wrote: $work/reach_replay.glb$" "$work/id.log" || { cat "$work/id.log"; echo "FAIL: no wrote: line for the .glb"; exit 1; }
  /usr/bin/python3 "$here/check_replay_glb.py" "$work/reach_replay.glb" --mot "$models/samples/reach_cycles_synthetic.mot" --suited yes
  cp "$work/reach_replay.glb" "$work/suited_replay.glb"
  glbs+=("$work/suited_replay.glb")
  # Written again over its own file (the signature in asset.generator), refused over a stranger's.
  "$tool" --urdf "$models/astronaut/astronaut.urdf" --kinematics "$models/samples/reach_cycles_synthetic.mot" \
    --output "$work/reach.sto" --replay-page > /dev/null
  /usr/bin/python3 "$here/check_replay_glb.py" "$work/reach_replay.glb" --mot "$models/samples/reach_cycles_synthetic.mot" --suited no
  glbs+=("$work/reach_replay.glb")
  echo "not a replay" > "$work/stranger_replay.glb"
  if "$tool" --urdf "$models/astronaut/astronaut.urdf" --kinematics "$models/samples/reach_cycles_synthetic.mot" \
      --output "$work/stranger.sto" --replay-page > /dev/null 2> "$work/stranger.err"; then
    echo "FAIL: inverse_dynamics replaced a .glb it did not write"; exit 1
  fi
  grep -q "stranger_replay.glb" "$work/stranger.err" || { echo "FAIL: the refusal does not name the file: $(cat "$work/stranger.err")"; exit 1; }
  [[ ! -e "$work/stranger.sto" ]] || { echo "FAIL: the refused run wrote its .sto"; exit 1; }
elif [[ "$what" == spartan_study ]]; then
  "$tool" --output "$work/study" --conditions rigid_unsuited,compliant_suited --no-figures --jobs 2 --replay-page > "$work/study.log"
  for c in rigid_unsuited compliant_suited thesis_start/rigid_unsuited thesis_start/compliant_suited; do
    suited=no
    [[ "$c" == *_suited ]] && suited=yes
    /usr/bin/python3 "$here/check_replay_glb.py" "$work/study/$c/replay.glb" --mot "$work/study/$c/coordinates.mot" \
      --suited "$suited" --stick "$work/study/$c/stick_points.csv" --task "$models/tasks/spartan_payload.csv"
    glbs+=("$work/study/$c/replay.glb")
  done
  grep -q "^wrote: $work/study/compliant_suited/replay.glb$" "$work/study.log" || { cat "$work/study.log"; echo "FAIL: no wrote: line"; exit 1; }
else
  # No settling after the motion: the replay is what is tested, not the ring-down.
  awk -F, 'BEGIN { OFS = "," } $1 == "settle_duration" { $2 = "0" } { print }' "$models/tasks/$what.csv" > "$work/$what.csv"
  conditions=rigid_unsuited,compliant_suited
  "$tool" --task "$work/$what.csv" --output "$work/out" --conditions "$conditions" --no-figures --jobs 2 \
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
if [[ "$what" == inverse_dynamics ]]; then
  # The validator can fail: an accessor one element longer than its data (same byte length of
  # JSON, so the container stays well formed) is an error it must report.
  /usr/bin/python3 - "${glbs[0]}" "$work/broken.glb" <<'PY'
import sys
data = open(sys.argv[1], "rb").read()
at = data.index(b'"count":601')
open(sys.argv[2], "wb").write(data[:at] + b'"count":602' + data[at + 11:])
PY
  if bash "$here/validate.sh" "$validator" "$node_dir" "$work/broken.glb" > "$work/broken.log"; then
    cat "$work/broken.log"; echo "FAIL: the validator passed a .glb whose accessor runs past its buffer view"; exit 1
  fi
  grep -q "[1-9][0-9]* errors" "$work/broken.log" || { cat "$work/broken.log"; echo "FAIL: no error counted"; exit 1; }
  echo "the validator refuses a broken .glb: $(head -1 "$work/broken.log")"
fi
echo "replay_run_test $what: passed"
