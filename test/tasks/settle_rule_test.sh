#!/usr/bin/env bash
# Tasks end at rest (issue 18): for every shipped task and condition, one more second of settling
# changes no joint's work (int |P| dt, summary.csv) by more than 1 % of that work + 0.1 mJ. The
# 0.1 mJ is the integration noise alone: a longer run takes another step sequence, and the
# smallest joints' work then moves by up to 0.03 mJ at rest (the module task's lumbar, measured
# 2026-12-18). The Spartan task keeps the thesis's 10 s (no settle) and says so in its file; for
# it the test checks that statement and that the kinetic energy left is small and reported.
# Labelled long (the handwheel settles for 40 s: two runs of about 40 s).
# Usage: settle_rule_test.sh EMUSIM_TASK MODELS_DIR WORK_DIR
set -euo pipefail
tool=$1 models=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
for task in handwheel hubble_module_extraction; do
  file=$models/tasks/$task.csv
  settle=$(awk -F, '$1 == "settle_duration" { print $2 }' "$file")
  [[ -n "$settle" ]] || { echo "$task: no settle_duration"; exit 1; }
  longer=$(echo "$settle + 1" | bc)
  sed "s/^settle_duration,$settle,/settle_duration,$longer,/" "$file" > "$work/${task}_longer.csv"
  "$tool" --task "$file" --output "$work/$task" --no-figures > /dev/null
  "$tool" --task "$work/${task}_longer.csv" --output "$work/${task}_longer" --no-figures > /dev/null
  /usr/bin/python3 - "$work/$task/summary.csv" "$work/${task}_longer/summary.csv" "$task" "$settle" <<'PY'
import csv, sys
a = {(r["condition"], r["coordinate"]): float(r["work_J"]) for r in csv.DictReader(open(sys.argv[1]))}
b = {(r["condition"], r["coordinate"]): float(r["work_J"]) for r in csv.DictReader(open(sys.argv[2]))}
assert a.keys() == b.keys() and len(a) == 4 * 31, "both runs: 4 conditions x 31 coordinates"
worst = max((abs(b[k] - a[k]) / (0.01 * a[k] + 1e-4), k) for k in a)
print(f"{sys.argv[3]}: settle {sys.argv[4]} s -> +1 s: worst change {worst[0]:.3f} of the allowance ({worst[1][0]} {worst[1][1]}: "
      f"{a[worst[1]]:.6g} -> {b[worst[1]]:.6g} J)")
sys.exit(0 if worst[0] <= 1.0 else 1)
PY
done
# The Spartan task: the thesis's window, stated, and the kinetic energy left reported per condition.
grep -q '^settle_duration,0,s,"\[M\] none: the thesis' "$models/tasks/spartan_payload.csv"
"$tool" --task spartan_payload --output "$work/spartan" --no-figures > /dev/null
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "final_kinetic_energy_J") k = i; next }
  { print "spartan_payload " $1 ": kinetic energy left " $k " J"; if (!k || $k > 1e-3 || $NF != "valid") bad = 1 }
  END { exit bad || NR != 5 }' "$work/spartan/checks.csv"
echo "settle rule: passed"
