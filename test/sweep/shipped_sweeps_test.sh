#!/usr/bin/env bash
# The two shipped sweeps in full, each one command, then their figures: the workspace map (under
# 2 minutes on 2 cores is the target; the wall time is printed) and the sensitivity sweep (its
# tornado plots and findings table). Labelled long.
# Usage: shipped_sweeps_test.sh EMUSIM_SWEEP PLOT_SWEEP_PY WORK_DIR
set -euo pipefail
sweep=$1 plot=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
start=$(date +%s.%N)
"$sweep" --sweep spartan_workspace_map --output "$work/map" > "$work/map.log"
end=$(date +%s.%N)
echo "workspace map: $(echo "$end - $start" | bc) s wall on $(nproc) cores"
test "$(awk -F, 'NR > 2' "$work/map/manifest.csv" | wc -l)" = 49
/usr/bin/python3 "$plot" "$work/map"
test -s "$work/map/figures/workspace_work.png" && test -s "$work/map/figures/workspace_premium.png"
# The thesis's grasp (offset exactly 0, 0: run r0045 of the 7 x 7 grid) ran in all four
# conditions: 4 x 31 coordinate rows, all ok.
grep -q '^r0045,0,0$' "$work/map/manifest.csv"
test "$(grep -c '^r0045,0,0,[a-z_]*,ok,' "$work/map/sweep.csv")" = 124
"$sweep" --sweep spartan_sensitivity --output "$work/sens" > "$work/sens.log"
/usr/bin/python3 "$plot" "$work/sens"
test -s "$work/sens/figures/tornado_totals.png" && test -s "$work/sens/findings_robustness.md"
grep -q "robust\|fragile\|not reproduced" "$work/sens/findings_robustness.csv"
echo "shipped sweeps: all checks passed"
