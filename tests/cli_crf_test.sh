#!/bin/sh
# `flypath assemble --crf N` reaches ffmpeg (issue 15): libx264 writes its
# settings into the stream ("... crf=10.0 ..."), read back here, and the same
# noisy frames make a larger MP4 at --crf 10 than at --crf 45.
# Usage: cli_crf_test.sh FLYPATH OIIOTOOL OUTPUT_DIR. Exits 77 without ffmpeg.
flypath=$1 oiiotool=$2 out=$3
command -v ffmpeg >/dev/null 2>&1 || { echo "SKIPPED: ffmpeg is not installed"; exit 77; }
rm -rf "$out" && mkdir -p "$out/frames" || exit 1
for i in 0 1 2 3 4 5; do
  "$oiiotool" --pattern noise:type=uniform:seed=$i 64x48 3 -d uint8 -o "$out/frames/frame_000$i.png" \
    || { echo "oiiotool failed"; exit 1; }
done
for crf in 10 45; do
  "$flypath" assemble "$out" --crf $crf --mp4 "$out/crf$crf.mp4" --no-gif --no-sheet --progress none \
    >"$out/crf$crf.txt" 2>&1 || { echo "--crf $crf exited $?: $(cat "$out/crf$crf.txt")"; exit 1; }
done
for crf in 10 45; do
  settings=$(grep -a -o 'crf=[0-9.]*' "$out/crf$crf.mp4")
  [ "$settings" = "crf=$crf.0" ] || { echo "FAIL: crf$crf.mp4 has '$settings', expected crf=$crf.0"; exit 1; }
done
small=$(stat -c %s "$out/crf45.mp4") large=$(stat -c %s "$out/crf10.mp4")
echo "crf 10: $large bytes, crf 45: $small bytes"
[ "$large" -gt "$small" ] || { echo "FAIL: --crf 10 is not larger than --crf 45"; exit 1; }
