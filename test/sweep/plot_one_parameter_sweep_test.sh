#!/usr/bin/env bash
# plot_sweep.py on a one-parameter sweep (payload mass at 3 values, 2 conditions): it draws
# figures/sweep_payload_mass.png, a PNG that is not blank (its pixels vary); and a folder with
# nothing to draw (two swept parameters other than the grasp offsets; a sweep whose runs all
# failed) says so, exits 0 and leaves no figures/ folder.
# Usage: plot_one_parameter_sweep_test.sh EMUSIM_SWEEP PLOT_SWEEP_PY WORK_DIR
set -euo pipefail
sweep=$1 plot=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
printf '%s\n' 'parameter,value,unit,source' 'task,spartan_payload,-,test' \
  'conditions,rigid_unsuited rigid_suited,-,test' 'condition_files,no,-,test' \
  'grid:payload_mass,600 1200 1800,kg,three masses' > "$work/mass.csv"
"$sweep" --sweep "$work/mass.csv" --output "$work/mass" --jobs 2 > "$work/sweep.log"
/usr/bin/python3 "$plot" "$work/mass" > "$work/plot.log"
grep -q "^wrote 1 figure(s) into $work/mass/figures$" "$work/plot.log" || { cat "$work/plot.log"; fail "no 'wrote 1 figure(s)' line"; }
png="$work/mass/figures/sweep_payload_mass.png"
[ -s "$png" ] || fail "$png not written"
# Not blank: a blank figure is one colour (variance 0); lines, axes and text give a spread.
/usr/bin/python3 - "$png" <<'PY'
import sys
import matplotlib.image as mpimg
a = mpimg.imread(sys.argv[1])[:, :, :3]
v = float(a.var())
h, w = a.shape[:2]
print(f"{sys.argv[1]}: {w} x {h} px, pixel variance {v:.4f}")
if v < 1e-3 or w < 400 or h < 200:
    sys.exit("FAIL: the figure looks blank")
# both panels drawn: the right half (the premium) is not blank either
if float(a[:, w // 2:].var()) < 1e-3:
    sys.exit("FAIL: the premium panel looks blank")
PY
# Nothing to draw, 1: two swept parameters (a second axis column copied from the first).
mkdir -p "$work/two"
awk -F, -v OFS=, '{ $2 = $2 OFS $2; if (NR == 1) sub(/payload_mass,payload_mass/, "payload_mass,arm_bias"); print }' \
  "$work/mass/sweep.csv" > "$work/two/sweep.csv"
head -1 "$work/two/sweep.csv" | grep -q '^run_id,payload_mass,arm_bias,condition,' || fail "the two-axis fixture"
/usr/bin/python3 "$plot" "$work/two" > "$work/two.log"
grep -q "nothing to draw: 2 swept parameters (payload_mass, arm_bias)" "$work/two.log" || { cat "$work/two.log"; fail "no 'nothing to draw' line"; }
[ ! -e "$work/two/figures" ] || fail "an empty figures/ folder left behind (two parameters)"
# Nothing to draw, 2: every run failed.
mkdir -p "$work/failed"
awk -F, -v OFS=, 'NR == 1 { print; next } { $4 = "failed"; $5 = "unreachable target"; print }' \
  "$work/mass/sweep.csv" > "$work/failed/sweep.csv"
/usr/bin/python3 "$plot" "$work/failed" > "$work/failed.log"
grep -q "nothing to draw: no run has a result" "$work/failed.log" || { cat "$work/failed.log"; fail "no 'nothing to draw' line (failed runs)"; }
[ ! -e "$work/failed/figures" ] || fail "an empty figures/ folder left behind (failed runs)"
echo "plot_sweep.py: a one-parameter sweep drawn; nothing to draw leaves no figures/"
