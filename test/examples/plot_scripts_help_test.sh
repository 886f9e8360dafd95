#!/usr/bin/env bash
# Every plotting script has a command line (argparse): --help prints its usage and exits 0; no
# argument prints the usage on stderr and exits 2, writing nothing.
# Usage: plot_scripts_help_test.sh SOURCE_DIR
set -euo pipefail
src=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
for s in tasks/tools/plot_task.py examples/plot_spartan_payload.py sweep/tools/plot_sweep.py \
         sweep/tools/plot_breakpoints.py suitmodel/tools/plot_identification.py examples/plot_elbow_hysteresis.py; do
  out=$(/usr/bin/python3 "$src/$s" --help) || fail "$s --help exited non-zero"
  grep -q "^usage: $(basename "$s")" <<< "$out" || fail "$s --help: no usage line"
  grep -q -- "-h, --help" <<< "$out" || fail "$s --help: no option list"
  rc=0
  err=$(/usr/bin/python3 "$src/$s" 2>&1 >/dev/null) || rc=$?
  [[ $rc -eq 2 ]] || fail "$s without arguments exited $rc, not 2"
  grep -q "^usage: $(basename "$s")" <<< "$err" || fail "$s without arguments: no usage on stderr"
done
echo "every plotting script has --help"
