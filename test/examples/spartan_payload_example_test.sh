#!/usr/bin/env bash
# Runs the spartan_payload example (the README's main job) end to end and checks its files;
# then checks that bad options get one 'error:' line, a non-zero exit and no results.
# usage: spartan_payload_example_test.sh EXAMPLE SCRATCH_DIR
set -uo pipefail
example=$1 dir=$2
rm -rf "$dir"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

mkdir -p "$dir"
"$example" --output "$dir/study" --replay > "$dir/study.out" || fail "the study exited non-zero"
cat "$dir/study.out"
# The console summary equals summary.csv by ConsoleTable's rule (check_console_summary.py).
/usr/bin/python3 "$(dirname "$0")/check_console_summary.py" spartan "$dir/study.out" "$dir/study" || fail "console summary"
for f in summary.csv checks.csv report.md; do [[ -s "$dir/study/$f" ]] || fail "$f missing"; done
[[ "$(head -1 "$dir/study/summary.csv")" == \
   "start,lower_body,suit,joint,work_J,active_work_J,passive_work_J,suit_work_J,positive_work_J,negative_work_J,max_torque_Nm,min_torque_Nm,final_angle_deg" ]] ||
  fail "summary header"
# 2 starts x 4 conditions x 7 joints (six reported + lumbar), the equilibrium start's rows first.
[[ "$(($(wc -l < "$dir/study/summary.csv") - 1))" -eq 56 ]] || fail "summary rows"
[[ "$(grep -c '^equilibrium,' "$dir/study/summary.csv")" -eq 28 && "$(grep -c '^thesis,' "$dir/study/summary.csv")" -eq 28 ]] ||
  fail "summary: 28 rows per start"
[[ "$(sed -n 2p "$dir/study/summary.csv" | cut -d, -f1)" == equilibrium ]] || fail "summary: the main start first"
# The thesis's start begins in its posture (shoulder 90 deg, elbow 5 deg: the report's posture
# table), the equilibrium start elsewhere (the arms settle toward their biases).
grep -q "^| thesis | unsuited | 0.0 | 47.0 | 52.0 | 90.0 | 5.0 | 0.0 |" "$dir/study/report.md" || fail "report: thesis start posture"
grep -q "^| equilibrium | unsuited |" "$dir/study/report.md" || fail "report: equilibrium start posture"
for c in rigid_unsuited rigid_suited compliant_unsuited compliant_suited; do
  [[ -s "$dir/study/thesis_start/$c/cumulative_work.csv" ]] || fail "thesis_start/$c missing"
done
# Net = active + passive in signed work cannot be read from |P| columns; what can: a joint the
# passive law alone moves has active work of the same size as its passive work, and no column is
# negative except negative_work_J and suit_work_J (the suit may return energy).
awk -F, 'NR > 1 { for (k = 5; k <= 7; ++k) if ($k < 0) { print "FAIL: negative work " $0; bad = 1 } } END { exit bad }' \
  "$dir/study/summary.csv" || failures=$((failures + 1))
grep -q "^## Who does the work (equilibrium start)" "$dir/study/report.md" || fail "report: who does the work"
grep -q "^Closest to the thesis's printed numbers: " "$dir/study/report.md" || fail "report: which reading matches"
for c in rigid_unsuited rigid_suited compliant_unsuited compliant_suited; do
  for f in coordinates.mot inverse_dynamics.sto cumulative_work.csv stick_points.csv; do
    [[ -s "$dir/study/$c/$f" ]] || fail "$c/$f missing"
  done
  grep -q "^inDegrees=yes" "$dir/study/$c/coordinates.mot" || fail "$c: .mot not in degrees"
  grep -q "r_elbow_flexion_moment" "$dir/study/$c/inverse_dynamics.sto" || fail "$c: no _moment columns"
done
# Self-checks: payload moved 0.25 m and hands within 1 mm in every condition; the replay ran
# (its accuracy is asserted in tasks_tests; here only that it is small: under 1 deg).
awk -F, 'NR > 1 { if (($3 - 0.25) ^ 2 > 1e-18 || $4 > 1 || $7 < 0 || $7 > 1) { print "FAIL: checks " $0; bad = 1 } }
         END { exit bad }' "$dir/study/checks.csv" || failures=$((failures + 1))
for t in "Table 4.1" "Table 4.2" "Table 4.3" "Qualitative findings" "Start: equilibrium" "The suit's own share" \
         "The rigid elbow and the thesis's suit damping" "as printed"; do
  grep -q "$t" "$dir/study/report.md" || fail "report lacks $t"
done
# The headline (issue 22): five lines under the title; its count is the findings table's, its
# premiums the Table 4.1 and 4.3 totals' (suited / unsuited); one premium form (x) throughout;
# no "-0.0", no list ending in "; ", no temporary folder's name.
python3 - "$dir/study/report.md" <<'PY' || fail "report headline"
import re, sys
lines = open(sys.argv[1]).read().splitlines()
head = lines[2:7]
assert all(l.startswith("- **") for l in head) and not lines[7].strip(), head
findings = [l for l in lines if re.match(r"^\| (10|[1-9]) \|", l) and re.search(r"\| \*\*(not )?reproduced\*\* \|", l)]
assert len(findings) == 10, len(findings)
held = sum("| **reproduced** |" in l for l in findings)
m = re.match(r"- \*\*(\d+) of 10 findings reproduced\*\*", head[0])
assert m and int(m.group(1)) == held, (head[0], held)
totals = [l for l in lines if l.startswith("| total |")]
assert len(totals) == 2, totals
for lower, row in zip(("rigid", "compliant"), totals):
    cells = [c.strip() for c in row.strip().strip("|").split("|")]
    ratio = float(cells[6]) / float(cells[5])  # from the two-decimal cells: within their rounding
    assert cells[7].endswith("x") and abs(float(cells[7][:-1]) - ratio) <= 0.01 * ratio + 0.006, (cells, ratio)
    assert f"{lower} total (Table" in head[3] and cells[7] in head[3], (head[3], cells[7])
text = "\n".join(lines)
assert not re.search(r"% \((un)?suited\)", text), "a premium in % (larger condition named)"
neg0 = re.search(r"(?<![0-9.])-0(\.0+)?(?![0-9.])", text)
assert not neg0, f"a negative zero: ...{text[max(0, neg0.start() - 40):neg0.end() + 10]}..."
assert not re.search(r";\s*(\||$)", text, re.M), "a list ending in '; '"
assert ".tmp-" not in text and ".emusim-staging-" not in text, "a temporary folder's name"
PY
for c in rigid_suited compliant_suited; do
  head -5 "$dir/study/$c/suit_joints.csv" | grep -q "^time_s,r_shoulder_suit_angle_deg," || fail "$c/suit_joints.csv header"
done
[[ ! -e "$dir/study/rigid_unsuited/suit_joints.csv" ]] || fail "an unsuited condition has suit_joints.csv"
[[ "$(head -1 "$dir/study/suit_major_loops.csv")" == "suit_joint,angle_deg,torque_increasing_Nm,torque_decreasing_Nm" ]] ||
  fail "suit_major_loops.csv header"
# The equilibrium start, as checks.csv reports it: the largest torque of the first 0.5 s within
# 10 % of the largest later, and joint accelerations at t = 0 below 1e-6 rad/s^2.
awk -F, 'NR > 1 { if ($8 > 1.1 * $9 || $12 > 1e-6) { print "FAIL: start " $0; bad = 1 } } END { exit bad }' \
  "$dir/study/checks.csv" || failures=$((failures + 1))
# The report's totals are the sums of the joints it says (Table 4.1: shoulder + elbow; 4.3: the
# six joints), to the report's two decimals.
python3 - "$dir/study" <<'PY' || fail "report totals"
import csv, sys
d = sys.argv[1]
work = {(r["lower_body"], r["suit"], r["joint"]): float(r["work_J"]) for r in csv.DictReader(open(d + "/summary.csv"))
        if r["start"] == "equilibrium"}  # the report's tables are the main start's
joints = {"rigid": ("shoulder", "elbow"), "compliant": ("ankle", "knee", "hip", "shoulder", "elbow", "wrist")}
rows = [l for l in open(d + "/report.md") if l.startswith("| total |")]
assert len(rows) == 2, rows
for lower, row in zip(("rigid", "compliant"), rows):
    cells = [c.strip() for c in row.strip().strip("|").split("|")]
    for suit, cell in (("unsuited", cells[5]), ("suited", cells[6])):
        expected = sum(work[(lower, suit, j)] for j in joints[lower])
        assert abs(float(cell) - expected) <= 0.005 + 1e-9, (lower, suit, cell, expected)
PY
for f in figure_4_3_rigid_stick_figures figure_4_4_rigid_joint_angles figure_4_5_rigid_joint_torques \
         figure_4_6_rigid_cumulative_work figure_4_7_compliant_stick_figures figure_4_8_compliant_joint_angles \
         figure_4_9_compliant_joint_torques figure_4_10_compliant_cumulative_work figure_suit_loops; do
  [[ "$(head -c 4 "$dir/study/figures/$f.png" 2>/dev/null | tail -c 3)" == "PNG" ]] || fail "$f.png"
done

expect_error() {  # expect_error NAME PATTERN ARGS...
  local name=$1 pattern=$2
  shift 2
  rm -rf "$dir/bad"
  "$example" "$@" > "$dir/stdout" 2> "$dir/stderr"
  local rc=$?
  [[ $rc -ne 0 ]] || fail "$name: exit code 0"
  [[ "$(grep -c . "$dir/stderr")" -eq 1 ]] || fail "$name: expected one stderr line, got: $(cat "$dir/stderr")"
  grep -q "^error: .*$pattern" "$dir/stderr" || fail "$name: stderr '$(cat "$dir/stderr")' lacks '$pattern'"
  [[ ! -e "$dir/bad" ]] || fail "$name: the output folder was created"
}
expect_error "no output" "--output DIR is required" --conditions rigid_suited
expect_error "unknown condition" "unknown condition 'floating_suited'" --output "$dir/bad" --conditions floating_suited
expect_error "bad interval" "--interval: '0.05' is not in (0, 0.01]" --output "$dir/bad" --interval 0.05
expect_error "unknown option" "unknown option '--speed'" --output "$dir/bad" --speed 2
expect_error "repeated condition" "condition 'rigid_suited' is given twice" --output "$dir/bad" --conditions rigid_suited,rigid_suited
expect_error "empty condition" "unknown condition ''" --output "$dir/bad" --conditions rigid_suited,
expect_error "too many frames" "gives 1000000 frames" --output "$dir/bad" --interval 1e-5
expect_error "tiny interval" "gives 1e+301 frames" --output "$dir/bad" --interval 1e-300
expect_error "hold too long" "hold time must be in \\[0, 60\\] s" --output "$dir/bad" --hold 1e300
# An output path with a quote and a space: the figures script runs without a shell.
"$example" --output "$dir/it's a dir" --conditions rigid_unsuited > /dev/null 2> "$dir/stderr" || fail "quoted path: $(cat "$dir/stderr")"
[[ "$(head -c 4 "$dir/it's a dir/figures/figure_4_3_rigid_stick_figures.png" 2>/dev/null | tail -c 3)" == "PNG" ]] || fail "quoted path: no figure"
"$example" --help | grep -q "^spartan_payload: " || fail "--help"
# Rerunning into the same folder with fewer conditions replaces the study whole: no stale
# condition folders, no temporary folders left beside it.
"$example" --output "$dir/study" --conditions rigid_unsuited --no-figures > /dev/null || fail "rerun"
[[ "$(ls "$dir/study" | grep -c _suited)" -eq 0 && -d "$dir/study/rigid_unsuited" ]] || fail "rerun left stale folders: $(ls "$dir/study")"
[[ "$(ls -a "$dir" | grep -c -e '\.emusim-')" -eq 0 ]] || fail "staging, old or lock files left: $(ls -a "$dir")"
# --output never deletes what is not a study: a folder with other files, or a file, is refused
# (before any simulation) and left as it was; a trailing slash names the same folder.
mkdir -p "$dir/mine" && echo "my notes" > "$dir/mine/notes.txt" && echo "a file" > "$dir/afile"
for target in "$dir/mine" "$dir/afile"; do
  "$example" --output "$target" --conditions rigid_unsuited --no-figures > /dev/null 2> "$dir/stderr" && fail "$target: exit 0"
  grep -q "^error: $target exists and " "$dir/stderr" || fail "$target: $(cat "$dir/stderr")"
done
[[ "$(cat "$dir/mine/notes.txt")" == "my notes" && "$(ls "$dir/mine")" == "notes.txt" && "$(cat "$dir/afile")" == "a file" ]] ||
  fail "a refused --output was changed"
# Names alone prove nothing: a user's folder holding only a report.md and figures/my_plot.png (the
# names a study writes), or the marker of an earlier version (which lists no files), is refused.
mkdir -p "$dir/lookalike/figures" && echo "mine" > "$dir/lookalike/report.md" && echo "png" > "$dir/lookalike/figures/my_plot.png"
"$example" --output "$dir/lookalike" --conditions rigid_unsuited --no-figures > /dev/null 2> "$dir/stderr" && fail "lookalike: exit 0"
grep -q "was not written by spartan_payload" "$dir/stderr" || fail "lookalike: $(cat "$dir/stderr")"
touch "$dir/lookalike/.emusim-study"
"$example" --output "$dir/lookalike" --conditions rigid_unsuited --no-figures > /dev/null 2> "$dir/stderr" && fail "old marker: exit 0"
grep -q "marker .emusim-study of an earlier emusim" "$dir/stderr" || fail "old marker: $(cat "$dir/stderr")"
[[ "$(cat "$dir/lookalike/report.md")" == "mine" && -f "$dir/lookalike/figures/my_plot.png" ]] || fail "lookalike was changed"
# A file the user added to a study is kept: the next run is refused.
echo "my notes" > "$dir/study/NOTES.md"
"$example" --output "$dir/study" --conditions rigid_unsuited --no-figures > /dev/null 2> "$dir/stderr" && fail "NOTES.md: exit 0"
grep -q "holds NOTES.md, which spartan_payload did not write" "$dir/stderr" || fail "NOTES.md: $(cat "$dir/stderr")"
rm "$dir/study/NOTES.md"
"$example" --output "$dir/study/" --conditions rigid_unsuited --no-figures > /dev/null 2> "$dir/stderr" || fail "trailing slash: $(cat "$dir/stderr")"
[[ -d "$dir/study/rigid_unsuited" && "$(ls -a "$dir" | grep -c -e '\.emusim-')" -eq 0 ]] || fail "trailing slash: $(ls -a "$dir")"
# A study that fails in a later condition (a bad suit file breaks only the suited ones) writes
# nothing and leaves the previous study untouched.
rm -rf "$dir/models" && cp -r "$(dirname "$0")/../../models" "$dir/models"
sed -i 's/^r_knee,r_knee_flexion,knee.csv,1,/r_knee,r_knee_flexion,knee.csv,2,/' "$dir/models/emu/suit.csv"
EMUSIM_MODELS_DIR="$dir/models" "$example" --output "$dir/study" --no-figures > /dev/null 2> "$dir/stderr" && fail "bad suit: exit 0"
grep -q "^error: .*suit.csv:.*r_knee.*sign must be 1 or -1" "$dir/stderr" || fail "bad suit: $(cat "$dir/stderr")"
[[ "$(ls "$dir/study")" == "$(printf 'checks.csv\nreport.md\nrigid_unsuited\nsuit_major_loops.csv\nsummary.csv\nthesis_start')" ]] ||
  fail "a failed study changed the old one: $(ls "$dir/study")"
# Break points in the report (issue 20): the shipped run's table (docs/breakpoints, made by
# emusim_sweep --breakpoints spartan_breakpoints on this code) must fit this study's verdicts, and
# its cells say where each finding breaks; a table whose baseline disagrees is refused.
bp="$(dirname "$0")/../../docs/breakpoints"
"$example" --output "$dir/bp_study" --no-figures --breakpoints "$bp" > /dev/null 2> "$dir/bp.err" || fail "--breakpoints: $(cat "$dir/bp.err")"
grep -q "^## Break points of the findings" "$dir/bp_study/report.md" || fail "report: no break-point table"
grep -q "^| 5 | .*| holds only for suit_loop_amplitude_knee 0.4375-3; " "$dir/bp_study/report.md" || fail "report: finding 5's break point"
grep -q "^| 1 | .*| holds by construction (a rigid lower body does no work); " "$dir/bp_study/report.md" || fail "report: finding 1 by construction"
mkdir -p "$dir/bp_other" && cp "$bp/breakpoints.md" "$dir/bp_other/"
sed 's/^7,arm_passive,0,0.1875$/7,arm_passive,0,3/' "$bp/breakpoints.csv" > "$dir/bp_other/breakpoints.csv"
"$example" --output "$dir/bp_bad" --no-figures --breakpoints "$dir/bp_other" > /dev/null 2> "$dir/bp_bad.err" && fail "other break points: exit 0"
grep -q "^error: --breakpoints .*bp_other: finding 7 fails in this study but holds at the break-point run's baseline" "$dir/bp_bad.err" ||
  fail "other break points: $(cat "$dir/bp_bad.err")"
[[ ! -e "$dir/bp_bad" ]] || fail "other break points: a study was written"
# Results that are not finite (a 1e308 kg payload) are an error, not 'inf' in summary.csv.
rm -rf "$dir/models" && cp -r "$(dirname "$0")/../../models" "$dir/models"
sed -i 's/^payload_mass,1200,/payload_mass,1e308,/' "$dir/models/tasks/spartan_payload.csv"
EMUSIM_MODELS_DIR="$dir/models" "$example" --output "$dir/bad" --conditions rigid_unsuited --no-figures > /dev/null 2> "$dir/stderr" &&
  fail "infinite payload: exit 0"
grep -q "^error: .*payload_mass.*outside its physical bounds \[0.01, 10000\] kg" "$dir/stderr" || fail "infinite payload: $(cat "$dir/stderr")"
[[ ! -e "$dir/bad" ]] || fail "infinite payload: output written"
if [[ $failures -ne 0 ]]; then echo "$failures check(s) failed"; exit 1; fi
echo "spartan_payload example passed"
