#!/usr/bin/env bash
# `flypath compare` passes --threads, --timeout and --progress to the render
# runner (issue 15), and --crf to compare.mp4's encoder, seen through
# tests/data/render/fake_povray.sh, which logs its arguments and can hang: no
# POV-Ray needed.
# Usage: cli_compare_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR (DATA_DIR: tests/data)
. "$(dirname "$0")/cli_test_lib.sh"
fake="$data/render/fake_povray.sh"
tiny="$data/compare_tiny.yaml"
export FAKE_POVRAY_MARKER="$out/marker" FAKE_POVRAY_IMAGE="$out/fake.png"
# The fake's frame: compare_tiny.yaml's 32x24.
oiiotool --pattern constant:color=0.2,0.4,0.6 32x24 3 -d uint8 -o "$FAKE_POVRAY_IMAGE" \
  || fail "oiiotool could not write the fake frame"

case "$case_name" in
threads-progress)
  # One povray at a time (-j 1) over 7 frames, so that frame 2's chunk (the
  # first 4) is not in the last wave, whose processes get a thread per core
  # whatever --threads says (src/render/runner_launch.cpp).
  [ "$(nproc)" -ge 2 ] || { echo "SKIPPED: --threads 2 needs 2 usable CPUs"; exit 77; }
  "$flypath" compare "$tiny" --modes squad,euler --frames 2-8 -j 1 --threads 2 --povray "$fake" \
    --progress none --no-mp4 -o "$out/none" >"$out/none.txt" 2>&1 \
    || fail "compare exited $? ($(cat "$out/none.txt"))"
  grep -q -- "+WT2$" "$out/none/squad/logs/frame_0002.log" \
    || fail "--threads 2 did not reach povray: $(cat "$out/none/squad/logs/frame_0002.log")"
  grep -q "frame_0002 rendered" "$out/none.txt" && fail "--progress none printed frames: $(cat "$out/none.txt")"
  grep -q "wrote 7 side-by-side frames" "$out/none.txt" || fail "output: $(cat "$out/none.txt")"
  # Without --threads povray gets the default, 1, and --progress lines names each
  # frame (so that the checks above can fail).
  "$flypath" compare "$tiny" --modes squad,euler --frames 2-8 -j 1 --povray "$fake" \
    --progress lines --no-mp4 -o "$out/lines" >"$out/lines.txt" 2>&1 \
    || fail "compare --progress lines exited $? ($(cat "$out/lines.txt"))"
  grep -q "frame_0002 rendered" "$out/lines.txt" || fail "--progress lines: $(cat "$out/lines.txt")"
  grep -q -- "+WT1$" "$out/lines/squad/logs/frame_0002.log" \
    || fail "default threads: $(cat "$out/lines/squad/logs/frame_0002.log")"
  ;;
timeout)
  FAKE_POVRAY_MODE=hang "$flypath" compare "$tiny" --modes squad,euler --frames 2 --timeout 0.5 \
    --povray "$fake" --progress none --no-mp4 -o "$out/t" >"$out/1.txt" 2>&1
  status=$?
  [ "$status" -eq 3 ] || fail "a hanging povray: exit $status, expected 3 ($(cat "$out/1.txt"))"
  grep -q "timed out after 0.5 s (--timeout)" "$out/1.txt" || fail "no timeout: $(cat "$out/1.txt")"
  grep -q "the report is written, the side-by-side sequence is not" "$out/1.txt" \
    || fail "output: $(cat "$out/1.txt")"
  ;;
crf)
  # --crf reaches compare.mp4's encoder as assemble's does: libx264 writes its settings
  # into the stream ("... crf=12.0 ..."), read back here; without --crf, assemble's default.
  command -v ffmpeg >/dev/null 2>&1 || { echo "SKIPPED: ffmpeg is not installed"; exit 77; }
  for crf in 12 default; do
    opt=(--crf "$crf") expect=$crf.0
    [ "$crf" = default ] && opt=() expect=23.0
    "$flypath" compare "$tiny" --modes squad,euler --frames 2-4 --povray "$fake" --progress none \
      "${opt[@]}" -o "$out/$crf" >"$out/$crf.txt" 2>&1 \
      || fail "compare ${opt[*]} exited $? ($(cat "$out/$crf.txt"))"
    settings=$(grep -a -o 'crf=[0-9.]*' "$out/$crf/compare.mp4") \
      || fail "compare ${opt[*]}: no x264 settings in compare.mp4 ($(cat "$out/$crf.txt"))"
    [ "$settings" = "crf=$expect" ] || fail "compare ${opt[*]}: compare.mp4 has $settings, expected crf=$expect"
    echo "compare ${opt[*]:-without --crf}: compare.mp4 encoded with $settings"
  done
  ;;
*) fail "unknown case $case_name" ;;
esac
