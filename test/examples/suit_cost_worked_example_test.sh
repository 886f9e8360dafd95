#!/usr/bin/env bash
# The README's worked example of the two commands, on the shipped SYNTHETIC samples:
#   1. identify_suit_joint on the elbow dynamometer recording -> DIR/suit.csv with that elbow;
#   2. inverse_dynamics --suit on the reach motion, with the shipped suit and with DIR/suit.csv.
# Checks: the sample motion is what its generator makes; the table of docs/tools/inverse_dynamics.md is this run's; the
# identified elbow's hysteresis work in the motion is that of the elbow the data were made from.
# Usage: suit_cost_worked_example_test.sh IDENTIFY INVERSE_DYNAMICS SOURCE_DIR WORK_DIR
set -euo pipefail
identify=$1 id=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
/usr/bin/python3 "$src/models/samples/make_reach_motion.py" "$work/reach.mot"
cmp "$work/reach.mot" "$src/models/samples/reach_cycles_synthetic.mot"

"$identify" --data "$src/models/samples/elbow_dynamometer_synthetic.csv" --output "$work/elbow" --joint elbow --no-figure > /dev/null
urdf=$src/models/astronaut/astronaut.urdf mot=$src/models/samples/reach_cycles_synthetic.mot
"$id" --urdf "$urdf" --kinematics "$mot" --output "$work/reach.sto" --suit
"$id" --urdf "$urdf" --kinematics "$mot" --output "$work/reach_identified.sto" --suit-joints "$work/elbow/suit.csv"

# The README's table (rounded to 0.01 J) against this run.
row() { awk -F, -v c="$1" '$1 == c { printf "%.2f %.2f %.2f %.2f\n", $2, $3, $4, $8 }' "$2"; }
for c in r_shoulder_flexion r_elbow_flexion r_knee_flexion r_ankle_flexion total; do
  got=$(row "$c" "$work/reach_suit_cost.csv")
  label=$c; [[ $c == total ]] && label="whole body (total)"
  readme=$(awk -F'|' -v c="$label" '{ gsub(/^ +| +$/, "", $2) } $2 == c { gsub(/ /, "", $3); gsub(/ /, "", $4); gsub(/ /, "", $5); gsub(/ /, "", $6); print $3, $4, $5, $6; exit }' "$src/docs/tools/inverse_dynamics.md")
  [[ "$got" == "$readme" ]] || { echo "README table row $c: README '$readme', this run '$got'"; exit 1; }
done
# The data were made from the shipped elbow model (plus noise). Its identified model is compared
# on what identification decides, the hysteresis: with the elbows' damping set to 0 in both suits
# (the damping c*thetadot^2 is 81 of the 84 J and the same in both), the work on the elbow suit
# joint is the hysteresis work alone. Observed 2.71 J against 2.56 J, 5.5 %: the model's
# held-out error (RMS 0.03 N m) is of that order against the 0.5-1 N m hysteresis width of this
# motion's +-30 deg loops inside the major loop. 10 % is twice the observed, not a derived bound.
mkdir -p "$work/shipped0" && cp "$src"/models/emu/*.csv "$work/shipped0/"
nodamp() { sed -E 's/^([rl]_elbow,[^,]*,[^,]*,[^,]*,[^,]*,)[^,]*,/\10,/' "$1" > "$2"; }
nodamp "$src/models/emu/suit.csv" "$work/shipped0/suit.csv"
nodamp "$work/elbow/suit.csv" "$work/elbow/suit_nodamp.csv"
grep -q '^r_elbow,r_elbow_flexion,elbow.csv,1,0,0,' "$work/shipped0/suit.csv"
"$id" --urdf "$urdf" --kinematics "$mot" --output "$work/h_shipped.sto" --suit-joints "$work/shipped0/suit.csv"
"$id" --urdf "$urdf" --kinematics "$mot" --output "$work/h_identified.sto" --suit-joints "$work/elbow/suit_nodamp.csv"
awk -F, 'NR == FNR { if ($1 == "r_elbow_flexion") ref = $8; next }
  $1 == "r_elbow_flexion" { d = ($8 - ref) / ref; if (d < 0) d = -d
    printf "elbow hysteresis work: shipped model %.4f J, identified %.4f J (%.2f %%)\n", ref, $8, 100 * d; exit (ref < 1 || d > 0.1) }' \
  "$work/h_shipped_suit_cost.csv" "$work/h_identified_suit_cost.csv"
echo "worked example: README table reproduced, identified elbow hysteresis work within 10 %"
