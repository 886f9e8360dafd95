#!/usr/bin/env bash
# A mistyped shipped name lists the shipped names (foundation ShippedFiles.h): emusim_task
# --task and emusim_sweep --sweep, --breakpoints; exit 2, one error line naming the option, the
# value and every shipped file of models/tasks or models/sweeps. A models folder without them
# is an installation error (exit 1) that names the folder and EMUSIM_MODELS_DIR.
# usage: shipped_names_test.sh EMUSIM_TASK EMUSIM_SWEEP MODELS_DIR SCRATCH_DIR
set -u
task_tool=$1 sweep_tool=$2 models=$3 dir=$4
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
rm -rf "$dir" && mkdir -p "$dir/empty_models" || exit 1
export EMUSIM_MODELS_DIR=$models

names() { for f in "$models/$1"/*.csv; do basename "$f" .csv; done; }
check() {  # check FOLDER OPTION TOOL ARGS...
  local folder=$1 option=$2
  shift 2
  "$@" > "$dir/out" 2> "$dir/err"
  local rc=$?
  [[ $rc -eq 2 ]] || fail "$option spartan: exit $rc, expected 2: $(cat "$dir/err")"
  [[ "$(wc -l < "$dir/err")" -eq 1 ]] || fail "$option spartan: expected one stderr line: $(cat "$dir/err")"
  grep -qF -- "error: $option 'spartan' is neither a file path nor a shipped" "$dir/err" || fail "$option spartan: $(cat "$dir/err")"
  local n count=0
  for n in $(names "$folder"); do
    grep -qE "[:,] $n(,|  *\(see --help\))" "$dir/err" || fail "$option spartan: the error does not list $n: $(cat "$dir/err")"
    count=$((count + 1))
  done
  [[ $count -ge 4 ]] || fail "only $count shipped files in $models/$folder"
  grep -q EMUSIM_MODELS_DIR "$dir/err" && fail "$option spartan: still points at EMUSIM_MODELS_DIR: $(cat "$dir/err")"
  [[ ! -e "$dir/o" ]] || fail "$option spartan: wrote $dir/o"
}
check tasks --task "$task_tool" --task spartan --output "$dir/o" --no-figures
check sweeps --sweep "$sweep_tool" --sweep spartan --output "$dir/o"
check sweeps --breakpoints "$sweep_tool" --breakpoints spartan --output "$dir/o"
EMUSIM_MODELS_DIR=$dir/empty_models "$task_tool" --task handwheel --output "$dir/o" > "$dir/out" 2> "$dir/err"
rc=$?
[[ $rc -eq 1 ]] || fail "no models/tasks: exit $rc, expected 1"
grep -qF "no shipped task files in $dir/empty_models/tasks (set EMUSIM_MODELS_DIR" "$dir/err" || fail "no models/tasks: $(cat "$dir/err")"

if [[ $failures -eq 0 ]]; then echo "shipped_names_test: passed"; else echo "shipped_names_test: $failures failure(s)"; exit 1; fi
