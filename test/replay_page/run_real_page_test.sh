#!/usr/bin/env bash
# The replay page of a real run in headless chromium (issue 24): emusim_task --replay-page on the
# Spartan payload task (compliant suited, no settling: the replay is tested, not the ring-down)
# with --video --video-frames 4: the tool's replay.html gets the same checks as the test .glb
# (browser_test.mjs, check_screens.py), the animation's duration and frame count against the run's
# coordinates.mot, and its replay.mp4 must hold 4 frames (ffprobe). Exit 77 (skipped) without the
# built page (npm), chromium or ffmpeg.
# usage: run_real_page_test.sh EMUSIM_TASK MODELS_DIR WEB_BUILD_DIR REPLAY_TEST_PAGE SOURCE_DIR WORK_DIR
set -euo pipefail
task_tool=$1 models=$2 web=$3 tool=$4 src=$5 work=$6
if [[ ! -f "$web/replay.bundle.js" ]]; then
  echo "SKIPPED: the replay page was not built ($web/replay.bundle.js missing: npm not found at configure time)"
  exit 77
fi
for program in /usr/bin/chromium ffprobe ffmpeg; do
  if ! command -v "$program" >/dev/null; then
    echo "SKIPPED: $program not found (apt-get install chromium ffmpeg)"
    exit 77
  fi
done
rm -rf "$work" && mkdir -p "$work"
awk -F, 'BEGIN { OFS = "," } $1 == "settle_duration" { $2 = "0" } { print }' "$models/tasks/spartan_payload.csv" \
  > "$work/spartan_payload.csv"
"$task_tool" --task "$work/spartan_payload.csv" --output "$work/out" --conditions compliant_suited --no-figures \
  --jobs 2 --replay-page --video --video-frames 4 > "$work/task.log"
cat "$work/task.log"
condition=$work/out/compliant_suited
# The tool's own page and video (writeReplay), named in its output.
for f in replay.glb replay.html replay.mp4; do
  [[ -s "$condition/$f" ]] || { echo "FAIL: emusim_task --replay-page --video wrote no $f"; exit 1; }
  grep -qx "wrote: $condition/$f" "$work/task.log" || { echo "FAIL: emusim_task did not print wrote: $condition/$f"; exit 1; }
done
counted=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of default=noprint_wrappers=1 \
          "$condition/replay.mp4")
[[ "$counted" == "nb_read_frames=4" ]] || { echo "FAIL: replay.mp4 has $counted, 4 frames asked (--video-frames 4)"; exit 1; }
cp "$condition/replay.html" "$work/replay.html"
# The recorded frames: the rows after coordinates.mot's header and its labels line.
read -r frames duration_s < <(awk 'body == 2 { n++; t = $1 } body == 1 { body = 2 } /^endheader/ { body = 1 }
                                  END { print n, t }' "$condition/coordinates.mot")
echo "coordinates.mot: $frames frames over $duration_s s"
node "$src/browser_test.mjs" "$web" "$work/replay.html" "$work" "$duration_s" "$frames"
/usr/bin/python3 "$src/check_screens.py" "$work/background.png" "$work/t1.png" "$work/t2.png" "$work/t1_again.png"
