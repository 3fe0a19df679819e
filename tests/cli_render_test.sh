#!/usr/bin/env bash
# End-to-end tests of `flypath render` and `flypath emit` (ctest: cli_render_*).
# Usage: cli_render_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
# Exits 77 (ctest: skipped) when povray is not installed.
set -uo pipefail
case_name=$1
flypath=$2
data=$3
out=$4/$case_name

fail() { echo "FAIL: $*" >&2; exit 1; }
last_line() { tail -n 1 "$1"; }
expect_last() {  # FILE TEXT
  [ "$(last_line "$1")" = "$2" ] || fail "last line of $1 is '$(last_line "$1")', expected '$2'"
}

need_povray() { command -v povray >/dev/null || { echo "SKIPPED: povray is not installed"; exit 77; }; }
rm -rf "$out"
mkdir -p "$out"
# The path and its scene in a scratch folder, so that the test may edit them.
cp "$data/tiny.yaml" "$data/tiny.pov" "$data/tiny_parts.inc" "$data/broken.yaml" \
   "$data/broken.pov" "$out/"

case "$case_name" in
resume)
  need_povray
  # Renders all, then nothing, then only what one edited key changes.
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --no-assemble --progress lines >"$out/1.txt" 2>&1 \
    || fail "first render exited $? ($(cat "$out/1.txt"))"
  expect_last "$out/1.txt" "rendered 10, skipped 0, failed 0"
  [ -f "$out/r/frames/frame_0009.png" ] || fail "no frame_0009.png"
  [ -f "$out/r/manifest.json" ] || fail "no manifest.json"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --no-assemble --progress lines >"$out/2.txt" 2>&1 \
    || fail "second render exited $?"
  expect_last "$out/2.txt" "rendered 0, skipped 10, failed 0"
  sed -i 's/position: \[6, 2, 1\]/position: [6, 2.5, 1.5]/' "$out/tiny.yaml"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --no-assemble --progress lines >"$out/3.txt" 2>&1 \
    || fail "third render exited $?"
  grep -q '^frame_0009 rendered' "$out/3.txt" || fail "the edited key's frame was not rendered"
  grep -q '^frame_0000 rendered' "$out/3.txt" && fail "frame 0, far from the edited key, was rendered again"
  last_line "$out/3.txt" | grep -Eq '^rendered [1-9], skipped [1-9], failed 0$' \
    || fail "unexpected summary '$(last_line "$out/3.txt")'"
  ;;
interrupt)
  # SIGINT while frames render: exit 130, no partial PNG, finished frames
  # kept, and the next run renders only the rest.
  need_povray
  export FAKE_POVRAY_MODE=hang-after-first FAKE_POVRAY_IMAGE="$out/fake.png"
  "$flypath" render "$out/tiny.yaml" -o "$out/seed" --frames 0 --no-assemble >/dev/null 2>&1 \
    || fail "seed render failed"
  cp "$out/seed/frames/frame_0000.png" "$out/fake.png"
  "$flypath" render "$out/tiny.yaml" -o "$out/i" --no-assemble --progress lines \
    --povray "$data/fake_povray.sh" -j 4 >"$out/1.txt" 2>&1 &
  pid=$!
  for _ in $(seq 1 500); do
    [ "$(ls "$out/i/frames" 2>/dev/null | grep -c '\.tmp-')" -ge 3 ] && break
    sleep 0.01
  done
  [ "$(ls "$out/i/frames" | grep -c '\.tmp-')" -ge 3 ] || fail "the fake povray never started"
  kill -INT "$pid"
  wait "$pid"
  status=$?
  [ "$status" -eq 130 ] || fail "interrupted render exited $status, expected 130"
  ls "$out/i/frames" | grep -q '\.tmp-' && fail "temporaries left: $(ls "$out/i/frames")"
  [ -f "$out/i/frames/frame_0000.png" ] || fail "the finished frame was not kept"
  [ "$(ls "$out/i/frames" | grep -c '\.png$')" -eq 1 ] || fail "partial frames: $(ls "$out/i/frames")"
  expect_last "$out/1.txt" "rendered 1, skipped 0, failed 0"
  grep -q "interrupted" "$out/1.txt" || fail "no word about the interruption"
  FAKE_POVRAY_MODE=ok "$flypath" render "$out/tiny.yaml" -o "$out/i" --no-assemble \
    --povray "$data/fake_povray.sh" >"$out/2.txt" 2>&1 || fail "resume exited $?"
  expect_last "$out/2.txt" "rendered 9, skipped 1, failed 0"
  ;;
syntax-error)
  need_povray
  "$flypath" render "$out/broken.yaml" -o "$out/b" --no-assemble --progress lines \
    >"$out/1.txt" 2>"$out/err.txt"
  status=$?
  [ "$status" -eq 3 ] || fail "exit $status, expected 3 (frames failed)"
  expect_last "$out/1.txt" "rendered 0, skipped 0, failed 2"
  grep -q "frame 0 failed: povray exit code" "$out/err.txt" || fail "no failure line: $(cat "$out/err.txt")"
  grep -q "broken.pov' line 5" "$out/err.txt" || fail "no scene line in: $(cat "$out/err.txt")"
  grep -q "logs/frame_0000.log" "$out/err.txt" || fail "no log named in: $(cat "$out/err.txt")"
  grep -q "2 frames failed: 0,1" "$out/err.txt" || fail "no list of failed frames"
  [ -f "$out/b/logs/frame_0000.log" ] || fail "no log"
  ;;
emit)
  need_povray
  "$flypath" emit "$out/tiny.yaml" -o "$out/e" --frames 0-1 >"$out/1.txt" 2>&1 || fail "emit exited $?"
  [ -f "$out/e/pov/frame_0001.pov" ] || fail "no scene file"
  [ -x "$out/e/render.sh" ] || fail "render.sh is not executable"
  [ "$(grep -c -- '^    [01]) clock=' "$out/e/render.sh")" -eq 2 ] || fail "render.sh has not one clock per frame"
  "$out/e/render.sh" || fail "render.sh exited $?"
  [ -f "$out/e/frames/frame_0001.png" ] || fail "render.sh wrote no frame"
  ;;
bad-frames)
  "$flypath" render "$out/tiny.yaml" -o "$out/f" --frames 10-99 >"$out/1.txt" 2>&1
  status=$?
  [ "$status" -eq 2 ] || fail "exit $status, expected 2 (bad input)"
  grep -q "out of range: the path has 10 frames (0-9)" "$out/1.txt" || fail "message: $(cat "$out/1.txt")"
  [ -e "$out/f/frames" ] && fail "a bad --frames wrote output"
  ;;
chunks)
  # --chunk-size/--chunk-index render one run of the selection; a past-the-end
  # index is a no-op; SLURM_ARRAY_TASK_ID stands in for --chunk-index; a
  # --frames range past the last frame is cut there.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/c" --chunk-size 4 --chunk-index 2 \
    --progress lines >"$out/1.txt" 2>&1 || fail "chunk 2 exited $? ($(cat "$out/1.txt"))"
  expect_last "$out/1.txt" "rendered 2, skipped 0, failed 0"
  grep -q "chunk 2 of chunks 0-2: frames 8 to 9 (2 frames)" "$out/1.txt" || fail "message: $(cat "$out/1.txt")"
  [ "$(ls "$out/c/frames")" = "$(printf 'frame_0008.png\nframe_0009.png')" ] \
    || fail "chunk 2 wrote $(ls "$out/c/frames" | tr '\n' ' ')"
  [ -e "$out/c/animation.gif" ] && fail "a chunk assembled"
  "$flypath" render "$out/tiny.yaml" -o "$out/c" --chunk-size 4 --chunk-index 3 >"$out/2.txt" 2>&1 \
    || fail "a past-the-end chunk exited $?"
  expect_last "$out/2.txt" "rendered 0, skipped 0, failed 0"
  grep -q "chunk 3 is past the end: the selection's 10 frames make 3 chunks of 4 (0-2); nothing to render" \
    "$out/2.txt" || fail "message: $(cat "$out/2.txt")"
  SLURM_ARRAY_TASK_ID=1 "$flypath" render "$out/tiny.yaml" -o "$out/c" --chunk-size 2 \
    --frames 0-9x3 --progress lines >"$out/3.txt" 2>&1 || fail "array task 1 exited $?"
  expect_last "$out/3.txt" "rendered 1, skipped 1, failed 0"  # frames 6 and 9; 9 is there
  [ -f "$out/c/frames/frame_0006.png" ] || fail "array task 1 did not render frame 6"
  "$flypath" render "$out/tiny.yaml" -o "$out/c" --chunk-size 4 >"$out/4.txt" 2>&1
  status=$?
  [ "$status" -eq 2 ] || fail "--chunk-size without an index exited $status, expected 2"
  grep -q "needs --chunk-index" "$out/4.txt" || fail "message: $(cat "$out/4.txt")"
  SLURM_ARRAY_TASK_ID=x "$flypath" render "$out/tiny.yaml" -o "$out/c" --chunk-size 4 >"$out/5.txt" 2>&1
  [ $? -eq 2 ] || fail "a bad SLURM_ARRAY_TASK_ID was accepted"
  "$flypath" render "$out/tiny.yaml" -o "$out/c" --frames 8-19 --no-assemble >"$out/6.txt" 2>&1 \
    || fail "--frames 8-19 on 10 frames exited $?"
  expect_last "$out/6.txt" "rendered 0, skipped 2, failed 0"
  grep -q "'8-19' cut at the last frame, 9" "$out/6.txt" || fail "message: $(cat "$out/6.txt")"
  ;;
povray-missing)
  "$flypath" render "$out/tiny.yaml" -o "$out/m" --povray /nonexistent/povray >"$out/1.txt" 2>&1
  status=$?
  [ "$status" -eq 4 ] || fail "exit $status, expected 4 (tool missing)"
  grep -q "apt-get install povray povray-includes" "$out/1.txt" || fail "message: $(cat "$out/1.txt")"
  ;;
assemble)
  need_povray
  # render assembles the finished frames at the end; --no-assemble leaves them alone.
  "$flypath" render "$out/tiny.yaml" -o "$out/a" --progress lines >"$out/1.txt" 2>&1 \
    || fail "render exited $? ($(cat "$out/1.txt"))"
  expect_last "$out/1.txt" "rendered 10, skipped 0, failed 0"
  for f in animation.gif contact_sheet.png; do
    [ -s "$out/a/$f" ] || fail "render did not assemble $f"
  done
  grep -q "animation.gif (10 frames" "$out/1.txt" || fail "no GIF line: $(cat "$out/1.txt")"
  "$flypath" render "$out/tiny.yaml" -o "$out/b" --no-assemble --progress lines >"$out/2.txt" 2>&1 \
    || fail "render --no-assemble exited $?"
  [ -e "$out/b/animation.gif" ] && fail "--no-assemble still wrote animation.gif"
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
