#!/usr/bin/env bash
# The console summaries (ConsoleTable.h's rule) against the CSVs the programs wrote:
#  1. emusim_task on the module task (rigid, unsuited and suited): the printed table equals
#     summary.csv and checks.csv rounded by the rule, every "wrote:" path exists, checks.csv is
#     not dumped, stdout holds no progress text; off a terminal the progress is plain lines on
#     stderr, the last one 2/2 conditions at 100 %;
#  2. inverse_dynamics --suit on that suited motion: the printed table equals its
#     _suit_cost.csv by the rule; suit_work_J is never blank; a coordinate the motion holds still
#     (constant in the .mot) costs exactly 0 in every column (no spline round-off).
# Usage: console_summary_test.sh EMUSIM_TASK INVERSE_DYNAMICS MODELS_DIR SCRIPT_DIR WORK_DIR
set -euo pipefail
task=$1 id=$2 models=$3 scripts=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$task" --task hubble_module_extraction --conditions rigid_unsuited,rigid_suited --output "$work/task" --no-figures \
  --jobs 2 > "$work/task.out" 2> "$work/task.err"
cat "$work/task.out"
/usr/bin/python3 "$scripts/check_console_summary.py" task "$work/task.out" "$work/task"
if grep -q "max_grasp_error_m\|joint_energy_net_J" "$work/task.out"; then fail "emusim_task still prints checks.csv"; fi
if grep -q "conditions, .* elapsed" "$work/task.out"; then fail "progress on stdout"; fi
grep -q "^emusim_task: 2/2 conditions, 100 %, [0-9]" "$work/task.err" || fail "no last progress line: $(cat "$work/task.err")"
if grep -q $'\r' "$work/task.err"; then fail "a terminal's carriage return in the log"; fi
head -1 "$work/task/checks.csv" | grep -q ",joint_energy_net_J," || fail "checks.csv: no joint_energy_net_J column"

mot=$work/task/rigid_suited/coordinates.mot
"$id" --urdf "$models/astronaut/astronaut.urdf" --kinematics "$mot" --output "$work/id.sto" --suit > "$work/id.out"
cat "$work/id.out"
/usr/bin/python3 "$scripts/check_console_summary.py" inverse_dynamics "$work/id.out" "$work/id_suit_cost.csv"
/usr/bin/python3 - "$mot" "$work/id_suit_cost.csv" <<'PY'
import csv, sys
lines = open(sys.argv[1]).read().splitlines()
h = lines.index("endheader")
labels = lines[h + 1].split("\t")
rows = [l.split("\t") for l in lines[h + 2:]]
still = [c for i, c in enumerate(labels) if i and len({r[i] for r in rows}) == 1]
cost = {r["coordinate"]: r for r in csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#"))}
blank = [(c, k) for c, r in cost.items() for k, v in r.items() if v == ""]
if blank:
    sys.exit(f"blank cells in the suit cost: {blank}")
# At least the knees and hips are held by the foot restraint (47 and 52 deg throughout).
if not {"r_knee_flexion", "r_hip_flexion"} <= set(still):
    sys.exit(f"the test needs coordinates held still; constant: {still}")
nonzero = [(c, k, v) for c in still for k, v in cost[c].items() if k != "coordinate" and float(v) != 0.0]
if nonzero:
    sys.exit(f"coordinates held still, yet not 0: {nonzero}")
print(f"suit cost: no blank cell; {len(still)} coordinates held still cost exactly 0")
PY
echo "console summaries: emusim_task and inverse_dynamics agree with their CSVs"
