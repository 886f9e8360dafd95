#!/usr/bin/env bash
# End-to-end checks of identify_suit_joint: the shipped synthetic sample (files, report, figure,
# and that the shipped identified files are what the tool gives), major-loop-only data, and every
# class of bad data getting one 'error:' line, a non-zero exit and nothing written.
# usage: identify_suit_joint_cli_test.sh TOOL GENERATOR SOURCE_DIR SCRATCH_DIR
set -u
tool=$1
generator=$2
src=$3
dir=$4
rm -rf "$dir" && mkdir -p "$dir"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
sample=$src/models/samples/elbow_dynamometer_synthetic.csv
shipped=$src/models/samples/elbow_identified

# The shipped sample is what its generator makes, byte for byte (reproducible provenance).
"$generator" "$src/models" "$dir/regenerated.csv" || fail "generator exited non-zero"
cmp -s "$dir/regenerated.csv" "$sample" || fail "the shipped sample differs from make_synthetic_dynamometer's output"

"$tool" --data "$sample" --output "$dir/elbow" --joint elbow > "$dir/stdout" 2> "$dir/stderr" || fail "sample run exited non-zero: $(cat "$dir/stderr")"
for f in elbow_major_loop.csv elbow_reversal_curves.csv elbow_measured_curves.csv elbow_replay.csv report.md report.csv elbow_identification.png; do
  [[ -s "$dir/elbow/$f" ]] || fail "sample run: $f missing or empty"
done
grep -q "8 measured reversal curves" "$dir/stdout" || fail "stdout: $(cat "$dir/stdout")"
# A joint of the shipped suit: DIR/suit.csv names the identified files for both elbows and
# copies of the other loops (the suit reads back: the tool checks it; here its rows).
[[ $(grep -c '^[rl]_elbow,.*,elbow_major_loop.csv,.*,elbow_reversal_curves.csv$' "$dir/elbow/suit.csv") == 2 ]] || fail "suit.csv: elbow rows"
for f in shoulder.csv knee.csv ankle.csv; do cmp -s "$dir/elbow/$f" "$src/models/emu/$f" || fail "suit.csv: $f not a copy of the shipped loop"; done
grep -q "suit file with this joint: .*/suit.csv" "$dir/stdout" || fail "stdout does not name suit.csv"
# The console summary equals report.csv by ConsoleTable's rule (check_console_summary.py).
cat "$dir/stdout"
/usr/bin/python3 "$src/test/examples/check_console_summary.py" quantities "$dir/stdout" "$dir/elbow/report.csv" ||
  fail "console summary against report.csv"
value() { awk -F, -v q="$1" '$1 == q { print $2 }' "$2"; }
# Replayed on its own data the model's error is the noise: sigma 0.15 N m within 10 % (see
# identification_test.cpp for the reason of the bound).
rms=$(value replay_rms_error_Nm "$dir/elbow/report.csv")
awk -v r="$rms" 'BEGIN { exit !(r > 0.135 && r < 0.165) }' || fail "replay RMS $rms N m not within 10 % of 0.15"
[[ "$(value reversal_curves_used "$dir/elbow/report.csv")" == 8 ]] || fail "report.csv: reversal_curves_used"
grep -q "^\*\*Coverage\*\*" "$dir/elbow/report.md" || fail "report.md has no coverage paragraph"
awk -F, 'NF != 4 { bad = 1 } END { exit bad }' "$dir/elbow/report.csv" || fail "report.csv: a row without exactly 4 fields"
# The shipped identified files are this run's (numbers equal to 1e-6: another libm's round-off
# moves the fitted exponent in its last digits, far below anything a user would read).
for f in elbow_major_loop.csv elbow_reversal_curves.csv report.csv; do
  paste -d, <(grep -v '^#' "$dir/elbow/$f") <(grep -v '^#' "$shipped/$f") | awk -F, '
    NR > 1 { n = NF / 2; for (i = 1; i <= n; ++i) if ($i ~ /^-?[0-9]/) { d = $i - $(i + n); if (d * d > 1e-12) bad = 1 } }
    END { exit bad }' || fail "shipped $f differs from the tool's output"
done

# Only a major loop: the generated family, said on stdout and in the report.
awk -F, '/^#/ || NR == 0 { next } { print }' "$sample" | awk -F, 'NR == 1 || $1 <= 11.6' > "$dir/major.csv"
"$tool" --data "$dir/major.csv" --output "$dir/major" --no-figure > "$dir/stdout" 2> "$dir/stderr" || fail "major-loop run: $(cat "$dir/stderr")"
grep -q "no interior reversal curves in the data: the model is the generated family" "$dir/stdout" || fail "major-loop stdout: $(cat "$dir/stdout")"
grep -q "generated family" "$dir/major/report.md" || fail "major-loop report.md"
[[ "$(value measured_reversal_curves "$dir/major/report.csv")" == 0 ]] || fail "major-loop report.csv"
[[ ! -e "$dir/major/joint_identification.png" ]] || fail "--no-figure drew a figure"
# 'joint' is no joint of the shipped suit: no suit.csv, and stdout says so.
[[ ! -e "$dir/major/suit.csv" ]] && grep -q "no suit.csv: 'joint' is no joint of" "$dir/stdout" || fail "major-loop run wrote or did not explain suit.csv"
# Existing folder: a rerun replaces the folder it wrote whole; a file the user added stops it,
# and the folder is left as it is; so is a folder it did not write (a copy of models/emu/), and
# an input inside the folder (its own suit.csv as --suit) is refused.
"$tool" --data "$dir/major.csv" --output "$dir/major" --no-figure > /dev/null || fail "rerun into its own folder"
touch "$dir/major/keep.txt"
"$tool" --data "$dir/major.csv" --output "$dir/major" --no-figure > /dev/null 2> "$dir/stderr" && fail "rerun over keep.txt: exit 0"
grep -q "holds keep.txt, which identify_suit_joint did not write" "$dir/stderr" || fail "rerun over keep.txt: $(cat "$dir/stderr")"
[[ -e "$dir/major/keep.txt" && -s "$dir/major/joint_major_loop.csv" ]] || fail "rerun over keep.txt: files changed"
rm -rf "$dir/emu" && cp -r "$(dirname "$0")/../../models/emu" "$dir/emu"
"$tool" --data "$sample" --joint elbow --output "$dir/emu" --no-figure > /dev/null 2> "$dir/stderr" && fail "into models/emu: exit 0"
grep -q "exists and was not written by identify_suit_joint" "$dir/stderr" || fail "into models/emu: $(cat "$dir/stderr")"
cmp -s "$dir/emu/suit.csv" "$(dirname "$0")/../../models/emu/suit.csv" || fail "into models/emu: suit.csv changed"
"$tool" --data "$sample" --joint elbow --output "$dir/elbow" --suit "$dir/elbow/suit.csv" --no-figure > /dev/null 2> "$dir/stderr" &&
  fail "--suit inside the output: exit 0"
grep -q "lies inside --output" "$dir/stderr" || fail "--suit inside the output: $(cat "$dir/stderr")"

expect_error() {  # expect_error NAME PATTERN ARGS...
  local name=$1 pattern=$2
  shift 2
  rm -rf "$dir/out"
  "$tool" "$@" --output "$dir/out" --no-figure > "$dir/stdout" 2> "$dir/stderr"
  local rc=$?
  [[ $rc -ne 0 ]] || fail "$name: exit code 0"
  [[ "$(wc -l < "$dir/stderr")" -eq 1 ]] || fail "$name: expected one stderr line, got: $(cat "$dir/stderr")"
  grep -q "^error: .*$pattern" "$dir/stderr" || fail "$name: stderr '$(cat "$dir/stderr")' lacks '$pattern'"
  [[ ! -e "$dir/out" ]] || fail "$name: the output folder was written"
  compgen -G "$dir/.out.emusim-*" > /dev/null && fail "$name: a staging or lock file was left behind"
}
data() { grep -v '^#' "$sample"; }
data | awk -F, 'NR == 1 || $1 <= 5.5' > "$dir/ramp.csv"                       # 0 -> 115 only
data | awk -F, 'NR == 1 { print; next } { print $1 "," $2 "," (-$3) }' > "$dir/ccw.csv"  # torque sign flipped
# 23.04 .. 85.4 s: the reversal curves and the last ascent to 115 deg, where the recording stops.
data | awk -F, 'NR == 1 || ($1 >= 23.04 && $1 <= 85.4)' > "$dir/nomajor.csv"
data | sed '500s/,[^,]*$/,nan/' > "$dir/nan.csv"
data | sed '1s/torque_Nm/torque/' > "$dir/nocolumn.csv"
data | sed '300,301d;700s/^[^,]*,/0,/' > "$dir/time.csv"
expect_error "no reversal" "ramp.csv: no reversal" --data "$dir/ramp.csv"
expect_error "counter-clockwise" "ccw.csv: the torque-angle loop is traversed counter-clockwise" --data "$dir/ccw.csv"
expect_error "too few curves" "nomajor.csv: too few curves: no descent starts at the highest angle" --data "$dir/nomajor.csv"
expect_error "non-finite" "nan.csv:500.*not finite" --data "$dir/nan.csv"
expect_error "missing column" "nocolumn.csv.*missing column 'torque_Nm'" --data "$dir/nocolumn.csv"
expect_error "time not increasing" "time.csv:698: time_s 0 does not follow" --data "$dir/time.csv"
expect_error "unreadable" "cannot open" --data "$dir/absent.csv"
# Implausible angles (issue 18). Radians in the angle_deg column: the elbow's loop spans 2 'deg'.
data | awk -F, 'NR == 1 { print; next } { printf "%s,%.6f,%s\n", $1, $2 * 3.14159265358979 / 180, $3 }' > "$dir/radians.csv"
expect_error "radians, named joint" "radians.csv: the recording spans -0.001857 .. 2.009 deg, less than a tenth of the elbow's range of motion \[0, 150\] deg.*radians in the angle_deg column" --data "$dir/radians.csv" --joint elbow
expect_error "radians, any joint" "radians.csv: the angle range .* deg is shorter than two grid spacings (4 deg); a loop recorded in radians" --data "$dir/radians.csv"
# An elbow recorded 200 deg off (another joint's angle, or a wrong zero): outside its range.
data | awk -F, 'NR == 1 { print; next } { print $1 "," ($2 + 200) "," $3 }' > "$dir/shifted.csv"
expect_error "outside the joint's range" "shifted.csv:2: angle 199.9 deg is implausible for the elbow: its suit angle on r_elbow_flexion spans \[0, 150\] deg" --data "$dir/shifted.csv" --joint elbow
# Fewer than two grid spacings of range: a 3 deg loop with the 2 deg grid (landed main accepted
# any range of three nodes, 2.01 deg among them).
data | awk -F, 'NR == 1 { print; next } { print $1 "," ($2 * 3 / 115.2) "," $3 }' > "$dir/narrow.csv"
expect_error "narrow range" "narrow.csv: the angle range .* deg is shorter than two grid spacings (4 deg)" --data "$dir/narrow.csv"
expect_error "bad joint name" "--joint NAME may contain" --data "$sample" --joint "../x"
expect_error "bad threshold" "--reversal-threshold: '-1' is not > 0" --data "$sample" --reversal-threshold -1
expect_error "unknown option" "unknown option '--speed'" --data "$sample" --speed 3
# Missing parent folders are created (and removed again by a run that fails: output_folder_test).
"$tool" --data "$sample" --output "$dir/absent/deeper/out" --no-figure > /dev/null 2> "$dir/stderr" || fail "missing parents: $(cat "$dir/stderr")"
[[ -s "$dir/absent/deeper/out/report.md" ]] || fail "missing parents: no report"
"$tool" --help | grep -q "^identify_suit_joint: " || fail "--help"

if [[ $failures -ne 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all identify_suit_joint checks passed"
