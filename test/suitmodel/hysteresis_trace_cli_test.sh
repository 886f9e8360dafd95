#!/usr/bin/env bash
# End-to-end checks of the hysteresis_trace tool: a good run, the Everett grid, and every
# class of bad input getting one 'error:' line, a non-zero exit and no output file.
# usage: hysteresis_trace_cli_test.sh TOOL SCRATCH_DIR
set -u
tool=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

printf 'time_s,angle_deg\n0,35\n1,74\n2,45\n3,64\n4,80\n5,35\n' > "$dir/motion.csv"
"$tool" --joint elbow --input "$dir/motion.csv" --output "$dir/trace.csv" || fail "good trace exited non-zero"
[[ "$(head -1 "$dir/trace.csv")" == "# written by emusim hysteresis_trace" ]] || fail "trace signature line"
[[ "$(sed -n 2p "$dir/trace.csv")" == "angle_deg,torque_Nm" ]] || fail "trace header"
[[ "$(wc -l < "$dir/trace.csv")" -eq 8 ]] || fail "trace must have one row per input row"
[[ "$(sed -n 3p "$dir/trace.csv")" == 35,* ]] || fail "trace keeps the input order"
# Torque at 80 deg after the 74/45 minor loop is back on the major increasing branch: it equals
# a direct ascent 35 -> 80 (wiping-out through the tool), printed with 17 digits.
printf 'angle_deg\n35\n80\n' > "$dir/direct.csv"
"$tool" --joint elbow --input "$dir/direct.csv" --output "$dir/direct_out.csv" || fail "direct run"
[[ "$(sed -n 7p "$dir/trace.csv")" == "$(sed -n 4p "$dir/direct_out.csv")" ]] || fail "wiping-out through the tool"

"$tool" --joint knee --everett 10 --output "$dir/everett.csv" || fail "everett grid exited non-zero"
[[ "$(sed -n 2p "$dir/everett.csv")" == "alpha_deg,beta_deg,everett_Nm" ]] || fail "everett header"
# 0..110 deg in 10-degree steps: 12 nodes, 12*13/2 = 78 rows with beta <= alpha.
[[ "$(($(wc -l < "$dir/everett.csv") - 2))" -eq 78 ]] || fail "everett grid row count"
# The ankle is the thesis's linear fit (a zero-width loop, no memory): 0.068 N m/deg from 0 deg.
printf 'angle_deg\n10\n-10\n10\n' > "$dir/ankle.csv"
"$tool" --joint ankle --input "$dir/ankle.csv" --output "$dir/ankle_out.csv" || fail "ankle run"
awk -F, 'NR > 2 { d = $2 - 0.068 * $1; if (d * d > 1e-20) { print "FAIL: ankle " $0; bad = 1 } } END { exit bad }' \
  "$dir/ankle_out.csv" || failures=$((failures + 1))
"$tool" --help | grep -q "^hysteresis_trace: " || fail "--help"
# Issue 19: the output never overwrites its input, nor a file the tool did not write; its own
# earlier output is replaced.
cp "$dir/motion.csv" "$dir/motion_copy.csv" && echo "my notes" > "$dir/notes.csv"
"$tool" --joint elbow --input "$dir/motion_copy.csv" --output "$dir/motion_copy.csv" 2> "$dir/stderr" && fail "output = input: exit 0"
grep -q "is the input of --input" "$dir/stderr" && cmp -s "$dir/motion.csv" "$dir/motion_copy.csv" || fail "output = input: $(cat "$dir/stderr")"
"$tool" --joint elbow --input "$dir/motion.csv" --output "$dir/notes.csv" 2> "$dir/stderr" && fail "user's file: exit 0"
grep -q "was not written by this tool" "$dir/stderr" && [[ "$(cat "$dir/notes.csv")" == "my notes" ]] || fail "user's file: $(cat "$dir/stderr")"
"$tool" --joint elbow --input "$dir/motion.csv" --output "$dir/trace.csv" || fail "rerun over its own output"

expect_error() {  # expect_error NAME PATTERN ARGS...
  local name=$1 pattern=$2
  shift 2
  rm -f "$dir/out.csv"
  "$tool" "$@" --output "$dir/out.csv" > "$dir/stdout" 2> "$dir/stderr"
  local rc=$?
  [[ $rc -ne 0 ]] || fail "$name: exit code 0"
  [[ "$(wc -l < "$dir/stderr")" -eq 1 ]] || fail "$name: expected one stderr line, got: $(cat "$dir/stderr")"
  grep -q "^error: .*$pattern" "$dir/stderr" || fail "$name: stderr '$(cat "$dir/stderr")' lacks '$pattern'"
  [[ ! -e "$dir/out.csv" ]] && ! compgen -G "$dir/.out.csv.emusim-partial*" > /dev/null || fail "$name: an output file was written"
}
printf 'time_s,angle\n0,1\n' > "$dir/nocol.csv"
printf 'angle_deg\n35\nforty\n' > "$dir/text.csv"
printf 'angle_deg\n35\nnan\n' > "$dir/nan.csv"
printf 'angle_deg,torque_increasing_Nm,torque_decreasing_Nm\n0,1,1\n10,0,2\n20,3,3\n' > "$dir/badloop.csv"
expect_error "unknown joint" "unknown suit joint 'wrist'" --joint wrist --input "$dir/motion.csv"
expect_error "missing column" "missing column 'angle_deg'" --joint elbow --input "$dir/nocol.csv"
expect_error "non-numeric" "text.csv:3.*not a number" --joint elbow --input "$dir/text.csv"
expect_error "non-finite" "nan.csv:3.*not finite" --joint elbow --input "$dir/nan.csv"
expect_error "unreadable" "cannot open" --joint elbow --input "$dir/absent.csv"
expect_error "bad loop file" "badloop.csv:3.*below the decreasing" --joint "$dir/badloop.csv" --input "$dir/motion.csv"
expect_error "unknown option" "unknown option '--speed'" --joint elbow --input "$dir/motion.csv" --speed 3
expect_error "bad initial" "--initial must be" --joint elbow --input "$dir/motion.csv" --initial sideways
expect_error "bad step" "--everett: 'fine' is not a finite number" --joint elbow --everett fine
expect_error "both modes" "exactly one of --input" --joint elbow --input "$dir/motion.csv" --everett 2
expect_error "grid too fine" "1e-09 deg is too fine for the 115 deg range.*at most 2001" --joint elbow --input "$dir/motion.csv" --node-spacing 1e-9
expect_error "everett too fine" "gives 19167 angles.*at most 2001" --joint elbow --everett 0.006

# Hardening (issue 10). Each case crashed, or wrote a wrong result with exit 0, before the fix.
# A tiny step overflowed the row count's conversion: an empty file and exit 0.
expect_error "everett step 1e-300" "--everett 1e-300 deg gives 1.15e.302 angles.*at most 2001" --joint elbow --everett 1e-300
grep -q -- "-9223372036854775808" "$dir/stderr" && fail "everett step 1e-300: overflowed count in the message"
# A loop spanning almost no angle left the reversal-curve family empty (segfault).
printf 'angle_deg,torque_increasing_Nm,torque_decreasing_Nm\n0,0,0\n1e-10,1,0.5\n2e-10,2,2\n' > "$dir/tinyloop.csv"
expect_error "loop spanning no angle" "too short for a grid" --joint "$dir/tinyloop.csv" --input "$dir/motion.csv"
# A node spacing far larger than the range (segfault): one cell, a valid model.
"$tool" --joint elbow --node-spacing 1e300 --input "$dir/motion.csv" --output "$dir/coarse.csv" || fail "node spacing 1e300"
[[ "$(wc -l < "$dir/coarse.csv")" -eq 8 ]] || fail "node spacing 1e300: one row per input row (and the signature line)"
# A data row starting with '#' was dropped as a comment: fewer output rows than input rows.
printf '# provenance\nangle_deg\n35\n#50\n60\n' > "$dir/hashrow.csv"
expect_error "row starting with #" "hashrow.csv:4.*'#50' is not a number" --joint elbow --input "$dir/hashrow.csv"
# A byte-order mark (spreadsheets write one) hid the column: "missing column 'angle_deg'".
printf '\xEF\xBB\xBFangle_deg\n35\n60\n' > "$dir/bom.csv"
"$tool" --joint elbow --input "$dir/bom.csv" --output "$dir/bom_out.csv" || fail "input with a byte-order mark"
# A 10 MB bad field was echoed whole in the error line.
{ printf 'angle_deg\n'; head -c 10000000 /dev/zero | tr '\0' x; printf '\n'; } > "$dir/bigfield.csv"
expect_error "10 MB bad field" "bigfield.csv:2.*10000000 bytes.*not a number" --joint elbow --input "$dir/bigfield.csv"
[[ "$(wc -c < "$dir/stderr")" -lt 400 ]] || fail "10 MB bad field: the error line has $(wc -c < "$dir/stderr") bytes"

if [[ $failures -ne 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all hysteresis_trace checks passed"
