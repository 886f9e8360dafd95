#!/usr/bin/env bash
# The replay page of a real run in headless chromium (issue 24): emusim_task --replay-page on the
# Spartan payload task (compliant suited, no settling: the replay is tested, not the ring-down),
# its condition folder written into replay.html by ReplayPage (replay_test_page --condition), and
# the same checks as on the test .glb (browser_test.mjs, check_screens.py), the animation's
# duration and frame count against the run's coordinates.mot. Exit 77 (skipped) without the built
# page (npm) or chromium.
# usage: run_real_page_test.sh EMUSIM_TASK MODELS_DIR WEB_BUILD_DIR REPLAY_TEST_PAGE SOURCE_DIR WORK_DIR
set -euo pipefail
task_tool=$1 models=$2 web=$3 tool=$4 src=$5 work=$6
if [[ ! -f "$web/replay.bundle.js" ]]; then
  echo "SKIPPED: the replay page was not built ($web/replay.bundle.js missing: npm not found at configure time)"
  exit 77
fi
if [[ ! -x /usr/bin/chromium ]]; then
  echo "SKIPPED: /usr/bin/chromium not found (apt-get install chromium)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
awk -F, 'BEGIN { OFS = "," } $1 == "settle_duration" { $2 = "0" } { print }' "$models/tasks/spartan_payload.csv" \
  > "$work/spartan_payload.csv"
"$task_tool" --task "$work/spartan_payload.csv" --output "$work/out" --conditions compliant_suited --no-figures \
  --jobs 2 --replay-page > "$work/task.log"
condition=$work/out/compliant_suited
EMUSIM_REPLAY_WEB_DIR=$web "$tool" --condition "$condition" "Spartan payload - compliant suited" "$work/replay.html"
# The recorded frames: the rows after coordinates.mot's header and its labels line.
read -r frames duration_s < <(awk 'body == 2 { n++; t = $1 } body == 1 { body = 2 } /^endheader/ { body = 1 }
                                  END { print n, t }' "$condition/coordinates.mot")
echo "coordinates.mot: $frames frames over $duration_s s"
node "$src/browser_test.mjs" "$web" "$work/replay.html" "$work" "$duration_s" "$frames"
/usr/bin/python3 "$src/check_screens.py" "$work/background.png" "$work/t1.png" "$work/t2.png" "$work/t1_again.png"
