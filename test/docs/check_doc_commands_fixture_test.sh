#!/usr/bin/env bash
# The command checks fail where they must: on the fixture, check_doc_commands.py must exit 1 and
# name the unmarked blocks (sh and python), the block without a language and the markers naming
# no CTest; and run_doc_block.sh must stop at the fixture's failing command (and failing python
# block) with exit 1, naming it.
# usage: check_doc_commands_fixture_test.sh TEST_DIR FIXTURE_DIR BUILD_DIR WORK
set -euo pipefail
here=$1 fixture=$2 build=$3 work=$4
fail=0
expect() {  # expect OUTPUT TEXT
  if ! grep -qF -- "$2" <<<"$1"; then echo "FAIL: no '$2'"; fail=1; fi
}
status=0
out=$(/usr/bin/python3 "$here/check_doc_commands.py" "$fixture" "$build" 2>&1) || status=$?
echo "$out"
if [[ $status -ne 1 ]]; then echo "FAIL: the checker exited $status, 1 expected"; fail=1; fi
expect "$out" 'README.md:5: a ```sh block needs the line'
expect "$out" 'README.md:11: a fenced block must name its language'
expect "$out" 'README.md:18: "docs.run.no_such_test" is no CTest'
expect "$out" 'README.md:25: "docs.run.fixture_fails" is no CTest'
expect "$out" 'README.md:33: a ```python block needs the line'
expect "$out" 'README.md:40: "docs.run.fixture_python_fails" is no CTest'

status=0
out=$(bash "$here/run_doc_block.sh" "$fixture" "$build" "$work" docs.run.fixture_fails "$fixture/README.md" 2>&1) || status=$?
echo "$out"
if [[ $status -ne 1 ]]; then echo "FAIL: the runner exited $status, 1 expected"; fail=1; fi
expect "$out" "command 2 exited 1 (0 expected): false"
if grep -qF 'never reached' <<<"$out"; then echo "FAIL: the runner went on after a failed command"; fail=1; fi
# A python block runs as one script, and its failure stops the runner too.
status=0
out=$(bash "$here/run_doc_block.sh" "$fixture" "$build" "$work-python" docs.run.fixture_python_fails "$fixture/README.md" 2>&1) || status=$?
echo "$out"
if [[ $status -ne 1 ]]; then echo "FAIL: the runner exited $status on a failing python block, 1 expected"; fail=1; fi
expect "$out" "the script runs"
expect "$out" "command 1 exited 3 (0 expected)"
exit $fail
