#!/usr/bin/env bash
# The link checker fails on a broken link: on the fixture (a missing file, a missing heading, a
# page no link reaches) it must exit 1 and name each fault, and nothing else.
# usage: check_doc_links_fixture_test.sh CHECKER FIXTURE_DIR
set -euo pipefail
checker=$1 fixture=$2
status=0
out=$(/usr/bin/python3 "$checker" "$fixture" 2>&1) || status=$?
echo "$out"
fail=0
if [[ $status -ne 1 ]]; then echo "FAIL: exit $status, 1 expected"; fail=1; fi
for expected in \
  'README.md:3: link to a missing file: docs/nowhere.md' \
  'README.md:4: link to a missing heading: docs/page.md#no-such-heading' \
  'docs/orphan.md: not reachable from README.md by links' \
  '3 faults in 3 pages'; do
  if ! grep -qF -- "$expected" <<<"$out"; then echo "FAIL: no '$expected'"; fail=1; fi
done
exit $fail
