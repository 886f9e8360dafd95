#!/usr/bin/env bash
# The replay video (issue 24, --video): ReplayPage::renderVideo renders 12 frames of a test page in
# headless chromium and encodes an MP4 with ffmpeg; ffprobe must count 12 frames, and a middle frame
# must not be blank (check_video_frame.py). Exit 77 (skipped) without the built page (npm), chromium
# or ffmpeg.
# usage: run_video_test.sh WEB_BUILD_DIR REPLAY_TEST_PAGE SOURCE_DIR WORK_DIR PYTHON
set -euo pipefail
web=$1 tool=$2 src=$3 work=$4 python=$5
if [[ ! -f "$web/replay.bundle.js" ]]; then
  echo "SKIPPED: the replay page was not built ($web/replay.bundle.js missing: npm not found at configure time)"
  exit 77
fi
for program in /usr/bin/chromium ffmpeg ffprobe; do
  if ! command -v "$program" >/dev/null; then
    echo "SKIPPED: $program not found (apt-get install chromium ffmpeg)"
    exit 77
  fi
done
rm -rf "$work" && mkdir -p "$work"
frames=12
"$python" "$src/make_test_glb.py" "$work/test.glb" "$work/curves.csv" 41
EMUSIM_REPLAY_WEB_DIR=$web "$tool" "$work/test.glb" "$work/curves.csv" "Test arm" "$work/replay.html" \
  --video "$work/replay.mp4" "$frames" 6
counted=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames,codec_name,width,height \
          -of default=noprint_wrappers=1 "$work/replay.mp4")
echo "$counted"
if ! grep -qx "nb_read_frames=$frames" <<<"$counted"; then
  echo "FAIL: the MP4 does not hold $frames frames"
  exit 1
fi
# Frame 6 (of 0..11) as a PNG: the arm raised.
ffmpeg -v error -y -i "$work/replay.mp4" -vf "select=eq(n\,6)" -frames:v 1 "$work/frame6.png"
"$python" "$src/check_video_frame.py" "$work/frame6.png"
