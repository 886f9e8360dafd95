#!/usr/bin/env bash
# The README's worked example of the two commands, on the shipped SYNTHETIC samples:
#   1. identify_suit_joint on the elbow dynamometer recording -> DIR/suit.csv with that elbow;
#   2. inverse_dynamics --suit on the reach motion, with the shipped suit and with DIR/suit.csv.
# Checks: the sample motion is what its generator makes; the README's table is this run's; the
# identified elbow costs what the elbow the data were made from costs, to 1 %.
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
  readme=$(awk -F'|' -v c="$label" '{ gsub(/^ +| +$/, "", $2) } $2 == c { gsub(/ /, "", $3); gsub(/ /, "", $4); gsub(/ /, "", $5); gsub(/ /, "", $6); print $3, $4, $5, $6; exit }' "$src/README.md")
  [[ "$got" == "$readme" ]] || { echo "README table row $c: README '$readme', this run '$got'"; exit 1; }
done
# The data were made from the shipped elbow model (plus noise): its identified model costs the
# same at the elbows to 1 % (observed 0.17 %: the fitted exponent 1.986 against 2, the loop's
# ends biased outward by the angle noise).
awk -F, 'NR == FNR { if ($1 == "r_elbow_flexion") ref = $4; next }
  $1 == "r_elbow_flexion" { d = ($4 - ref) / ref; if (d < 0) d = -d; printf "elbow suit cost: shipped %.3f J, identified %.3f J (%.2f %%)\n", ref, $4, 100 * d; exit (d > 0.01) }' \
  "$work/reach_suit_cost.csv" "$work/reach_identified_suit_cost.csv"
echo "worked example: README table reproduced, identified elbow within 1 %"
