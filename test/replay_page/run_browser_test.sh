#!/usr/bin/env bash
# The replay page in Debian's headless chromium (issue 24): a small animated .glb (make_test_glb.py)
# written into replay.html by ReplayPage (replay_test_page), opened from file://; the page must get
# ready, draw the body (pixels differ from the background in the view's centre), move between two
# times, and log no console error. Exit 77 (skipped) without the built page (npm) or chromium.
# usage: run_browser_test.sh WEB_BUILD_DIR REPLAY_TEST_PAGE SOURCE_DIR WORK_DIR PYTHON
set -euo pipefail
web=$1 tool=$2 src=$3 work=$4 python=$5
if [[ ! -f "$web/replay.bundle.js" ]]; then
  echo "SKIPPED: the replay page was not built ($web/replay.bundle.js missing: npm not found at configure time)"
  exit 77
fi
if [[ ! -x /usr/bin/chromium ]]; then
  echo "SKIPPED: /usr/bin/chromium not found (apt-get install chromium)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$python" "$src/make_test_glb.py" "$work/test.glb" "$work/curves.csv" 41
EMUSIM_REPLAY_WEB_DIR=$web "$tool" "$work/test.glb" "$work/curves.csv" "Test arm <replay> & payload" "$work/replay.html"
# Every placeholder of the template was filled, the title escaped.
for placeholder in @TITLE@ @GLB_BASE64@ @CURVES_JSON@ @BUNDLE@; do
  if grep -qF "$placeholder" "$work/replay.html"; then
    echo "FAIL: $placeholder left in replay.html"
    exit 1
  fi
done
grep -qF "<title>Test arm &lt;replay&gt; &amp; payload</title>" "$work/replay.html"
node "$src/browser_test.mjs" "$web" "$work/replay.html" "$work" 2.0 41
"$python" "$src/check_screens.py" "$work/background.png" "$work/t1.png" "$work/t2.png" "$work/t1_again.png"
