#!/usr/bin/env bash
# Invalid sweep files: each is one `error:` line naming the file, the line and the value, exit 1,
# and nothing is written (no output folder, no temporary folder).
# Usage: bad_sweep_files_test.sh EMUSIM_SWEEP WORK_DIR
set -euo pipefail
sweep=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
head='parameter,value,unit,source
task,spartan_payload,-,test'

bad() {  # expected-message-fragment, then the rows after the header and task row
  local expect=$1 file="$work/bad.csv"
  shift
  printf '%s\n' "$head" "$@" > "$file"
  if "$sweep" --sweep "$file" --output "$work/out" --prepare 2> "$work/err"; then
    echo "accepted: $*"; exit 1
  fi
  test "$(wc -l < "$work/err")" = 1
  grep -q "^error: .*$expect" "$work/err" || { echo "expected '$expect', got: $(cat "$work/err")"; exit 1; }
  test ! -e "$work/out"
  test -z "$(ls -d "$work"/out.tmp-* 2> /dev/null)"
}
bad "bad.csv:3: 'grid:payload_colour' = '1 2'.*unknown sweep parameter" "grid:payload_colour,1 2,kg,test"
bad "bad.csv:3: 'grid:payload_mass' = '1200 20000'.*outside the physical range" "grid:payload_mass,1200 20000,kg,test"
bad "bad.csv:3: 'grid:payload_mass' = ''.*no values (an empty grid)" "grid:payload_mass,,kg,test"
bad "bad.csv:3: 'grid:payload_mass' = '1000:0:1200'.*whole number" "grid:payload_mass,1000:0:1200,kg,test"
bad "bad.csv:3: 'grid:payload_mass' = '1000:300:1200'.*whole number" "grid:payload_mass,1000:300:1200,kg,test"
bad "bad.csv:3: 'grid:payload_mass' = '1000:100'.*START:STEP:STOP" "grid:payload_mass,1000:100,kg,test"
bad "bad.csv:4: 'list:payload_mass' = '1300'.*given twice" "grid:payload_mass,1200,kg,test" "list:payload_mass,1300,kg,test"
bad "bad.csv:3: 'grid:payload_mass' = '1200'.*unit must be 'kg', found ''" "grid:payload_mass,1200,,test"
bad "bad.csv:3: 'grid:grasp_offset_x' = '0.1'.*unit must be 'm', found 'mm'" "grid:grasp_offset_x,0.1,mm,test"
bad "bad.csv:3: 'grid:payload_mass' = '1200'.*source (or reason) column is empty" "grid:payload_mass,1200,kg,"
bad "bad.csv:3: 'perturb:arm_passive' = '150'.*in (0, 100) %" "perturb:arm_passive,150,%,test"
bad "bad.csv:3: perturb:grasp_offset_x: its base value is 0" "perturb:grasp_offset_x,10,%,test"
bad "bad.csv:4: perturb rows cannot be mixed" "grid:payload_mass,1200,kg,test" "perturb:arm_passive,10,%,test"
bad "bad.csv:4: list 'payload_size_x' has 1 values" "list:payload_mass,1000 1200,kg,test" "list:payload_size_x,2,m,test"
bad "bad.csv:3: 'conditions' = 'rigid_suited floating'" "conditions,rigid_suited floating,-,test" "grid:payload_mass,1200,kg,test"
bad "bad.csv:3: 'colour' = 'red'.*unknown item" "colour,red,-,test"
bad "bad.csv: nothing varies" "conditions,rigid_suited,-,test"
bad "bad.csv:3: .grid:path_distance. = .0 0.1..*outside the physical range \[0.001, 1\]" "grid:path_distance,0 0.1,m,test"
# A step far larger than its span gave [STOP] alone (START dropped); repeated values repeated runs.
bad "bad.csv:3: 'grid:payload_mass' = '1000:1e12:1200': range '1000:1e12:1200': the span 200 is 2e-10 steps of 1e+12; (STOP - START) / STEP must be a whole number >= 1" "grid:payload_mass,1000:1e12:1200,kg,test"
bad "bad.csv:3: 'grid:grasp_offset_x' = '0:1e308:1'.*the span 1 is 1e-308 steps of 1e+308" "grid:grasp_offset_x,0:1e308:1,m,test"
bad "bad.csv:3: list points 1 and 2 are the same (grasp_offset_x 0): the same runs would run twice" "list:grasp_offset_x,0 0 0,m,test"
bad "bad.csv:3: list points 1 and 3 are the same (payload_mass 1000, payload_size_x 2)" "list:payload_mass,1000 1200 1000,kg,test" "list:payload_size_x,2 2 2,m,test"
bad "bad.csv:3: 'grid:payload_mass' = '1200 1000 1200': value 1200 is given more than once" "grid:payload_mass,1200 1000 1200,kg,test"
# scan: rows (one-at-a-time over multipliers): unit, sign, mixing, clipping, base 0, repeats.
bad "bad.csv:3: 'scan:arm_passive' = '0 1 2': unit must be 'factor', found '%'" "scan:arm_passive,0 1 2,%,test"
bad "bad.csv:3: 'scan:arm_passive' = '-1 2': multiplier -1 is negative" "scan:arm_passive,-1 2,factor,test"
bad "bad.csv:3: scan rows cannot be mixed with grid, list or perturb rows" "scan:arm_passive,0 2,factor,test" "perturb:suit_damping,10,%,test"
bad "bad.csv:4: scan rows cannot be mixed with grid, list or perturb rows" "grid:payload_mass,1200,kg,test" "scan:arm_passive,0 2,factor,test"
bad "bad.csv:3: scan:suit_reversal_exponent: multipliers 0 and 0.25 both give 0.5 1 (clipped to the physical range \[0.5, 3\])" "scan:suit_reversal_exponent,0 0.25 2,factor,test"
bad "bad.csv:3: scan:grasp_offset_x: its base value is 0" "scan:grasp_offset_x,0 2,factor,test"
bad "bad.csv:3: 'scan:arm_passive' = '2 0 2': value 2 is given more than once" "scan:arm_passive,2 0 2,factor,test"
bad "bad.csv:3: 'scan:arm_colour' = '2'.*unknown sweep parameter" "scan:arm_colour,2,factor,test"
# What a run checks at its start is checked at prepare: the recording interval against each
# run's duration, with the run and the numbers.
bad "bad.csv: run r0000: task spartan_payload: the recording interval 0.003 s does not divide the task's duration 10 s" "record_interval,0.003,s,test" "grid:payload_mass,1200,kg,test"
bad "bad.csv: run r0001: task spartan_payload: the recording interval 0.01 s does not divide the task's duration 2.005 s" "grid:path_duration,2 2.005,s,test"
# The shipped break-point scan is valid: 1 baseline + 9 groups x 6 multipliers + the exponent's 5.
"$sweep" --sweep spartan_breakpoints --output "$work/shipped_scan" --prepare > "$work/shipped_scan.log"
grep -q "60 runs x 4 conditions" "$work/shipped_scan.log" || { cat "$work/shipped_scan.log"; exit 1; }
grep -q '^r0054,payload_mass,x0 (clipped to 1 kg),' "$work/shipped_scan/manifest.csv" || { cat "$work/shipped_scan/manifest.csv"; exit 1; }
# --breakpoints: usage errors (exit 2) and a sweep file without scan rows (exit 1, nothing written).
usage() {  # expected-message-fragment, then the arguments
  local expect=$1 rc=0
  shift
  "$sweep" "$@" 2> "$work/err" > /dev/null || rc=$?
  test "$rc" = 2 || { echo "exit $rc, not 2: $*"; exit 1; }
  grep -q -- "$expect" "$work/err" || { echo "expected '$expect', got: $(cat "$work/err")"; exit 1; }
}
usage "--resolution: '0' is not in (0, 1]" --breakpoints spartan_breakpoints --output "$work/out" --resolution 0
usage "--resolution needs --breakpoints" --sweep spartan_sensitivity --output "$work/out" --resolution 0.1
usage "--breakpoints FILE is its own mode" --breakpoints spartan_breakpoints --sweep spartan_sensitivity --output "$work/out"
usage "--breakpoints FILE is its own mode: not with --collect" --breakpoints spartan_breakpoints --collect "$work/out"
rc=0
"$sweep" --breakpoints spartan_sensitivity --output "$work/out" 2> "$work/err" > /dev/null || rc=$?
test "$rc" = 1
grep -q "^error: .*spartan_sensitivity.csv: a break-point search needs scan: rows" "$work/err" || { cat "$work/err"; exit 1; }
test ! -e "$work/out"
echo "bad sweep files: all rejected, nothing written"
