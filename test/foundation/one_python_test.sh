#!/usr/bin/env bash
# One Python for every script: with a python3 earlier on the PATH that cannot run them (here a
# stand-in that fails, as a pyenv or conda python3 without matplotlib would), the scripts in
# bin/ and the programs' figure steps still run, with the interpreter cmake chose.
# usage: one_python_test.sh BIN_DIR CONFIGURED_PYTHON SOURCE_DIR
set -euo pipefail
bin=$1 python=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

mkdir "$work/path"
printf '#!/bin/sh\necho "the wrong python3 ran: $0 $*" >&2\nexit 97\n' > "$work/path/python3"
chmod +x "$work/path/python3"
export PATH="$work/path:$PATH"
[[ "$(command -v python3)" == "$work/path/python3" ]] || fail "the stand-in python3 is not first on the PATH"

# Every script in bin/ starts with the configured interpreter, and runs as a command.
scripts=("$bin"/*.py)
((${#scripts[@]} >= 6)) || fail "expected at least 6 scripts in $bin, found ${#scripts[@]}"
for s in "${scripts[@]}"; do
  first=$(head -n 1 "$s")
  [[ "$first" == "#!$python" ]] || fail "$s starts with '$first', not '#!$python'"
  [[ -x "$s" ]] || fail "$s is not executable"
done
"$bin/plot_sweep.py" --help > "$work/help.txt" || fail "bin/plot_sweep.py --help failed"
grep -q '^usage:' "$work/help.txt" || fail "bin/plot_sweep.py --help printed no usage line"

# A program's figure step: emusim_task draws its figures with the configured interpreter.
"$bin/emusim_task" --task handwheel --conditions rigid_unsuited --jobs 1 --output "$work/hw" > "$work/task.log" 2>&1 ||
  { cat "$work/task.log" >&2; fail "emusim_task with figures failed with the stand-in python3 first on the PATH"; }
for f in figure_stick figure_torques figure_work; do
  [[ -s "$work/hw/figures/$f.png" ]] || fail "emusim_task drew no figures/$f.png"
done
echo "ok: ${#scripts[@]} scripts and emusim_task's figures ran with $python, not the PATH's python3"
