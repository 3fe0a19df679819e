#!/usr/bin/env bash
# End-to-end tests of `flypath render` and `flypath emit` (ctest: cli_render_*).
# Usage: cli_render_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
# Exits 77 (ctest: skipped) when povray is not installed.
. "$(dirname "$0")/cli_test_lib.sh"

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
  ls "$out/i/frames" | contains '\.tmp-' && fail "temporaries left: $(ls "$out/i/frames")"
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
  grep -q "2 frames failed: 0-1 (rerun with --frames 0-1 after fixing)" "$out/err.txt" || fail "no list of failed frames"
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
  # --threads is povray's +WT, as render's (POV-Ray's log names the trace threads, the
  # last "using N thread(s)"); THREADS in the environment overrides it.
  "$flypath" emit "$out/tiny.yaml" -o "$out/t" --frames 0 --threads 2 >"$out/2.txt" 2>&1 \
    || fail "emit --threads 2 exited $?"
  "$out/t/render.sh" >/dev/null || fail "render.sh of emit --threads 2 exited $?"
  used=$(grep -o 'using [0-9]* thread' "$out/t/logs/frame_0000.log" | tail -n 1)
  [ "$used" = "using 2 thread" ] || fail "emit --threads 2: povray traced $used(s)"
  rm -f "$out/t/frames/frame_0000.png"
  THREADS=1 "$out/t/render.sh" >/dev/null || fail "THREADS=1 render.sh exited $?"
  used=$(grep -o 'using [0-9]* thread' "$out/t/logs/frame_0000.log" | tail -n 1)
  [ "$used" = "using 1 thread" ] || fail "THREADS=1: povray traced $used(s)"
  used=$(grep -o 'using [0-9]* thread' "$out/e/logs/frame_0000.log" | tail -n 1)
  [ "$used" = "using 1 thread" ] || fail "emit without --threads: povray traced $used(s)"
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
  [ -e "$out/m" ] && fail "a missing povray left an output folder: $(ls -a "$out/m")"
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
folder-size)
  # issue 15: a render of another size into the same OUTDIR mixed 64x48 and
  # 32x24 frames, then failed in assemble. Now it is refused, or replaces the
  # frames with --force.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --progress none >"$out/1.txt" 2>&1 \
    || fail "first render exited $? ($(cat "$out/1.txt"))"
  cp "$out/r/animation.gif" "$out/old.gif"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --size 32x24 --frames 0-9x2 --progress none \
    >"$out/2.txt" 2>&1
  status=$?
  [ "$status" -eq 2 ] || fail "exit $status, expected 2 ($(cat "$out/2.txt"))"
  grep -q "holds frames at 64x48; this render is at 32x24" "$out/2.txt" || fail "message: $(cat "$out/2.txt")"
  grep -q -- "-o $out/r-32x24" "$out/2.txt" || fail "no -o suggested: $(cat "$out/2.txt")"
  grep -q -- "--force to replace its frames" "$out/2.txt" || fail "no --force suggested"
  grep -q "^rendered" "$out/2.txt" && fail "it rendered: $(cat "$out/2.txt")"
  cmp -s "$out/old.gif" "$out/r/animation.gif" || fail "the GIF was changed"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --size 32x24 --frames 0-9x2 --progress none \
    --force >"$out/3.txt" 2>&1 || fail "--force exited $? ($(cat "$out/3.txt"))"
  grep -q "removed the frames at 64x48" "$out/3.txt" || fail "no word about the removal: $(cat "$out/3.txt")"
  expect_last "$out/3.txt" "rendered 5, skipped 0, failed 0"
  [ "$(ls "$out/r/frames" | grep -c '\.png$')" -eq 5 ] || fail "frames: $(ls "$out/r/frames")"
  grep -q "animation.gif (5 frames" "$out/3.txt" || fail "GIF: $(cat "$out/3.txt")"
  "$flypath" assemble "$out/r" --no-mp4 --progress none >"$out/4.txt" 2>&1 \
    || fail "assemble after --force exited $? ($(cat "$out/4.txt"))"
  # The same path file through a link is the same path.
  ln -s tiny.yaml "$out/link.yaml"
  "$flypath" render "$out/link.yaml" -o "$out/r" --size 32x24 --frames 0-9x2 --no-assemble \
    --progress none >"$out/5.txt" 2>&1 || fail "render through a link exited $? ($(cat "$out/5.txt"))"
  expect_last "$out/5.txt" "rendered 0, skipped 5, failed 0"
  ;;
stale-frames)
  # issue 11: 10 frames, then the path shortened to 7 and rendered into the
  # same OUTDIR: assemble took all 10 without a word.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --no-assemble --progress none >/dev/null 2>&1 \
    || fail "first render exited $?"
  sed -i 's/frame: 6/frame: 4/; s/frame: 9/frame: 6/' "$out/tiny.yaml"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --progress none >"$out/1.txt" 2>&1 \
    || fail "second render exited $? ($(cat "$out/1.txt"))"
  grep -q "holds 3 frame files the path no longer has (7-9; it has 7 frames): assemble leaves them out" "$out/1.txt" \
    || fail "render did not report the stale frames: $(cat "$out/1.txt")"
  grep -q "animation.gif (7 frames" "$out/1.txt" || fail "render assembled: $(cat "$out/1.txt")"
  expect_last "$out/1.txt" "rendered 5, skipped 2, failed 0"
  "$flypath" assemble "$out/r" --no-mp4 --progress none >"$out/2.txt" 2>&1 \
    || fail "assemble exited $? ($(cat "$out/2.txt"))"
  grep -q "left out 3 frame files of .* that the path no longer has (7-9" "$out/2.txt" \
    || fail "assemble did not say what it left out: $(cat "$out/2.txt")"
  grep -q "animation.gif (7 frames" "$out/2.txt" || fail "GIF: $(cat "$out/2.txt")"
  grep -q "missing" "$out/2.txt" && fail "a warning about missing frames: $(cat "$out/2.txt")"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --no-assemble --force --progress none >"$out/3.txt" 2>&1 \
    || fail "--force exited $?"
  [ "$(ls "$out/r/frames" | grep -c '\.png$')" -eq 7 ] || fail "--force left: $(ls "$out/r/frames")"
  ;;
stride)
  # issue 15: --frames 0-9x3 played every 3rd frame at the path's fps and
  # warned about the frames it skipped on purpose.
  need_povray
  sed -i 's/^fps: 24/fps: 30/' "$out/tiny.yaml"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --frames 0-9x3 --progress none >"$out/1.txt" 2>&1 \
    || fail "render exited $? ($(cat "$out/1.txt"))"
  grep -q "missing" "$out/1.txt" && fail "warned about frames outside the selection: $(cat "$out/1.txt")"
  # 30 fps / 3 = 10 fps: 10/100 s per frame, with or without ffmpeg.
  grep -q "animation.gif (4 frames, 10/100 s each = 10 fps)" "$out/1.txt" \
    || fail "the stride does not play at fps/3: $(cat "$out/1.txt")"
  rm "$out/r/frames/frame_0006.png"
  "$flypath" assemble "$out/r" --no-mp4 --progress none >"$out/2.txt" 2>&1 \
    || fail "assemble exited $? ($(cat "$out/2.txt"))"
  grep -q "frames missing from .*: 6 (1 frame in 1 gap of the selection 0-9x3); assembling the 3 that are there" "$out/2.txt" \
    || fail "no warning about the missing frame of the selection: $(cat "$out/2.txt")"
  ;;
assemble-defaults)
  # issue 15: assemble assumed 24 fps; it now takes the path's from the manifest.
  need_povray
  sed -i 's/^fps: 24/fps: 20/' "$out/tiny.yaml"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --no-assemble --progress none >/dev/null 2>&1 \
    || fail "render exited $?"
  grep -q '"fps": 20' "$out/r/manifest.json" || fail "no fps in the manifest: $(cat "$out/r/manifest.json")"
  grep -q '"selection": "0-9"' "$out/r/manifest.json" || fail "no selection in the manifest"
  "$flypath" assemble "$out/r" --no-mp4 --progress none >"$out/1.txt" 2>&1 || fail "assemble exited $?"
  grep -q "animation.gif (10 frames, 5/100 s each = 20 fps)" "$out/1.txt" || fail "GIF: $(cat "$out/1.txt")"
  "$flypath" assemble "$out/r" --no-mp4 --fps 10 --progress none >"$out/2.txt" 2>&1 || fail "assemble --fps exited $?"
  grep -q "animation.gif (10 frames, 10/100 s each = 10 fps)" "$out/2.txt" || fail "--fps: $(cat "$out/2.txt")"
  ;;
start-number)
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --start-number 1 --progress lines >"$out/1.txt" 2>&1 \
    || fail "render exited $? ($(cat "$out/1.txt"))"
  [ -f "$out/r/frames/frame_0001.png" ] && [ -f "$out/r/frames/frame_0010.png" ] \
    || fail "frames: $(ls "$out/r/frames")"
  [ -e "$out/r/frames/frame_0000.png" ] && fail "frame_0000.png written with --start-number 1"
  [ -f "$out/r/logs/frame_0010.log" ] || fail "logs: $(ls "$out/r/logs")"
  grep -q "^frame_0010 rendered" "$out/1.txt" || fail "progress names: $(cat "$out/1.txt")"
  grep -q "animation.gif (10 frames" "$out/1.txt" || fail "GIF: $(cat "$out/1.txt")"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --progress none >"$out/2.txt" 2>&1
  [ $? -eq 2 ] || fail "another start number into the folder was not refused: $(cat "$out/2.txt")"
  grep -q "named frame_0001.png for frame 0; this render is named frame_0000.png for frame 0" "$out/2.txt" \
    || fail "message: $(cat "$out/2.txt")"
  ;;
emit-start-number)
  # issue 15: render had --start-number, emit did not; the scenes and render.sh's
  # frames are named as render names them, and render.sh's FRAMES count from 0.
  need_povray
  "$flypath" emit "$out/tiny.yaml" -o "$out/e" --frames 0-1 --start-number 1 >"$out/1.txt" 2>&1 \
    || fail "emit exited $? ($(cat "$out/1.txt"))"
  [ -f "$out/e/pov/frame_0001.pov" ] && [ -f "$out/e/pov/frame_0002.pov" ] \
    || fail "scenes: $(ls "$out/e/pov")"
  [ -e "$out/e/pov/frame_0000.pov" ] && fail "frame_0000.pov written with --start-number 1"
  "$out/e/render.sh" >"$out/2.txt" 2>&1 || fail "render.sh exited $? ($(cat "$out/2.txt"))"
  expect_last "$out/2.txt" "rendered 2, skipped 0, failed 0"
  [ "$(ls "$out/e/frames")" = "$(printf 'frame_0001.png\nframe_0002.png')" ] \
    || fail "render.sh wrote $(ls "$out/e/frames" | tr '\n' ' ')"
  [ -f "$out/e/logs/frame_0002.log" ] || fail "logs: $(ls "$out/e/logs")"
  # Frame 1 is frame_0002 (rendered); frame 2 was not emitted.
  "$out/e/render.sh" 1 >"$out/3.txt" 2>&1 || fail "render.sh 1 exited $? ($(cat "$out/3.txt"))"
  expect_last "$out/3.txt" "rendered 0, skipped 1, failed 0"
  "$out/e/render.sh" 2 >"$out/4.txt" 2>&1
  [ $? -eq 2 ] || fail "render.sh 2 did not exit 2 ($(cat "$out/4.txt"))"
  grep -q "frame 2 was not emitted (no pov/frame_0003.pov)" "$out/4.txt" || fail "message: $(cat "$out/4.txt")"
  # The same frames as render --start-number 1 draws, by the same names.
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --frames 0-1 --start-number 1 --no-assemble \
    --no-report --progress none >"$out/5.txt" 2>&1 || fail "render exited $? ($(cat "$out/5.txt"))"
  [ "$(ls "$out/r/frames")" = "$(ls "$out/e/frames")" ] || fail "render wrote $(ls "$out/r/frames" | tr '\n' ' ')"
  ;;
folder-orientation)
  # issue 15: the record stored the orientation mode without enforcing it: a
  # render with another --orientation, or of the path with its mode edited,
  # mixed its frames with the folder's.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --frames 0-3 --progress none >"$out/1.txt" 2>&1 \
    || fail "first render exited $? ($(cat "$out/1.txt"))"
  cp "$out/r/animation.gif" "$out/old.gif"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --frames 0-1 --orientation euler --progress none \
    >"$out/2.txt" 2>&1
  status=$?
  [ "$status" -eq 2 ] || fail "--orientation euler: exit $status, expected 2 ($(cat "$out/2.txt"))"
  grep -q "holds frames in squad orientation; this render is in euler orientation" "$out/2.txt" \
    || fail "message: $(cat "$out/2.txt")"
  grep -q -- "-o $out/r-euler" "$out/2.txt" || fail "no -o suggested: $(cat "$out/2.txt")"
  grep -q -- "--force to replace its frames" "$out/2.txt" || fail "no --force suggested"
  grep -q "^rendered" "$out/2.txt" && fail "it rendered: $(cat "$out/2.txt")"
  cmp -s "$out/old.gif" "$out/r/animation.gif" || fail "the GIF was changed"
  # The path file's own mode edited: the same refusal.
  printf 'interpolation:\n  orientation: slerp\n' >>"$out/tiny.yaml"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --frames 0-1 --progress none >"$out/3.txt" 2>&1
  status=$?
  [ "$status" -eq 2 ] || fail "the edited mode: exit $status, expected 2 ($(cat "$out/3.txt"))"
  grep -q "holds frames in squad orientation; this render is in slerp orientation" "$out/3.txt" \
    || fail "message: $(cat "$out/3.txt")"
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --frames 0-1 --force --progress none >"$out/4.txt" 2>&1 \
    || fail "--force exited $? ($(cat "$out/4.txt"))"
  grep -q "removed the frames in squad orientation" "$out/4.txt" || fail "no word about the removal: $(cat "$out/4.txt")"
  expect_last "$out/4.txt" "rendered 2, skipped 0, failed 0"
  [ "$(ls "$out/r/frames" | grep -c '\.png$')" -eq 2 ] || fail "frames: $(ls "$out/r/frames")"
  grep -q '"orientation": "slerp"' "$out/r/manifest.json" || fail "record: $(cat "$out/r/manifest.json")"
  ;;
wide-names)
  # 10001 frames (0-10000): every name has 5 digits, so they sort in frame order.
  sed -i 's/^fps: 24/fps: 1000/; s/frame: 9$/frame: 10/' "$out/tiny.yaml"
  sed -i 's/- frame: \([0-9]*\)$/- time: \1/' "$out/tiny.yaml"
  "$flypath" emit "$out/tiny.yaml" -o "$out/e" --frames 0,10000 >"$out/1.txt" 2>&1 \
    || fail "emit exited $? ($(cat "$out/1.txt"))"
  [ -f "$out/e/pov/frame_00000.pov" ] && [ -f "$out/e/pov/frame_10000.pov" ] \
    || fail "scenes: $(ls "$out/e/pov")"
  grep -q "^name_format='frame_%05d'$" "$out/e/render.sh" || fail "render.sh: $(cat "$out/e/render.sh")"
  ;;
report-cap)
  # A path of more frames than the report page holds (100,001 here: 0-100000)
  # renders the selected frames and says why there is no page; 100,000 frames
  # still get one.
  need_povray
  sed -i 's/^fps: 24/fps: 10000/; s/frame: 9$/frame: 10/' "$out/tiny.yaml"
  sed -i 's/- frame: \([0-9]*\)$/- time: \1/' "$out/tiny.yaml"
  # Nor does it load the image module for the page (0.35 CPU-s): glibc's
  # LD_DEBUG=files logs every library the run loads, dlopen included.
  mkdir -p "$out/ld1" "$out/ld2"
  LD_DEBUG=files LD_DEBUG_OUTPUT="$out/ld1/ld" \
    "$flypath" render "$out/tiny.yaml" -o "$out/r" --frames 0,100000 --size 16x12 --no-assemble \
    --progress lines >"$out/1.txt" 2>&1 || fail "render exited $? ($(cat "$out/1.txt"))"
  expect_last "$out/1.txt" "rendered 2, skipped 0, failed 0"
  grep -qx "flypath: note: no report page: the path has 100001 frames, the page shows at most 100000" \
    "$out/1.txt" || fail "no note: $(cat "$out/1.txt")"
  [ -e "$out/r/index.html" ] && fail "a report page was written for 100001 frames"
  grep -lq 'libflypath_images' "$out"/ld1/ld.* && fail "the image module was loaded for no page"
  sed -i 's/^fps: 10000/fps: 9999.9/' "$out/tiny.yaml"
  LD_DEBUG=files LD_DEBUG_OUTPUT="$out/ld2/ld" \
    "$flypath" render "$out/tiny.yaml" -o "$out/r2" --frames 0 --size 16x12 --no-assemble \
    --progress lines >"$out/2.txt" 2>&1 || fail "render exited $? ($(cat "$out/2.txt"))"
  grep -q "no report page" "$out/2.txt" && fail "a note for $(grep -o 'has [0-9]* frames' "$out/2.txt")"
  [ -f "$out/r2/index.html" ] || fail "no report page for 100000 frames: $(cat "$out/2.txt")"
  grep -lq 'libflypath_images' "$out"/ld2/ld.* || fail "LD_DEBUG did not show the image module loading"
  ;;
assemble-interrupt|render-assembly-interrupt)
  # issue 15: Ctrl-C during assemble (alone, or at the end of render) killed
  # flypath by the signal, with no message, and left .animation.tmp-PID.* behind.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --progress none >/dev/null 2>&1 || fail "render exited $?"
  cp "$out/r/animation.mp4" "$out/old.mp4"
  mkdir -p "$out/bin"
  cp "$data/fake_ffmpeg.sh" "$out/bin/ffmpeg"
  export FAKE_FFMPEG_MARKER="$out/ffmpeg-started"
  if [ "$case_name" = assemble-interrupt ]; then
    PATH="$out/bin:$PATH" "$flypath" assemble "$out/r" --progress lines >"$out/1.txt" 2>&1 &
  else
    PATH="$out/bin:$PATH" "$flypath" render "$out/tiny.yaml" -o "$out/r" --progress lines >"$out/1.txt" 2>&1 &
  fi
  pid=$!
  for _ in $(seq 1 1000); do [ -e "$FAKE_FFMPEG_MARKER" ] && break; sleep 0.01; done
  [ -e "$FAKE_FFMPEG_MARKER" ] || fail "ffmpeg never ran: $(cat "$out/1.txt")"
  ls -a "$out/r" | contains '\.tmp-' || fail "no temporary while ffmpeg ran: $(ls -a "$out/r")"
  kill -INT "$pid"
  wait "$pid"
  status=$?
  [ "$status" -eq 130 ] || fail "exit $status, expected 130 ($(cat "$out/1.txt"))"
  grep -q "interrupted: assembly stopped, its temporaries removed" "$out/1.txt" \
    || fail "no message: $(cat "$out/1.txt")"
  ls -a "$out/r" | contains '\.tmp-' && fail "temporaries left: $(ls -a "$out/r")"
  cmp -s "$out/old.mp4" "$out/r/animation.mp4" || fail "the old MP4 was changed"
  if [ "$case_name" = render-assembly-interrupt ]; then
    expect_last "$out/1.txt" "rendered 0, skipped 10, failed 0"
  fi
  pgrep -f "$out/bin/ffmpeg" >/dev/null && fail "the fake ffmpeg still runs"
  ;;
progress)
  # issue 15: assembly was silent (the bar sat at its end for 17 s), and the
  # bar's "fps" read as the path's frame rate.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --progress bar >"$out/bar.out" 2>"$out/bar.err" \
    || fail "render --progress bar exited $?"
  grep -q "frames/s" "$out/bar.out" || fail "the bar does not say frames/s: $(cat "$out/bar.out")"
  grep -q 'frames  [0-9.]* fps' "$out/bar.out" && fail "the bar still says fps: $(cat "$out/bar.out")"
  grep -q "assembling \[#*-*\] 10/10 frames" "$out/bar.err" || fail "no assembly bar on stderr: $(cat "$out/bar.err")"
  grep -q "finishing the GIF" "$out/bar.err" || fail "no GIF step: $(cat "$out/bar.err")"
  grep -q "assembling" "$out/bar.out" && fail "assembly progress on stdout"
  "$flypath" assemble "$out/r" --progress lines >"$out/lines.out" 2>"$out/lines.err" || fail "assemble exited $?"
  grep -q "^assembling 10 frames into animation.gif, animation.mp4, contact_sheet.png$" "$out/lines.err" \
    || fail "lines: $(cat "$out/lines.err")"
  grep -q "^assembling: finishing the contact sheet$" "$out/lines.err" || fail "lines: $(cat "$out/lines.err")"
  "$flypath" assemble "$out/r" --progress none >"$out/none.out" 2>"$out/none.err" || fail "assemble exited $?"
  grep -q "assembling" "$out/none.err" && fail "--progress none: $(cat "$out/none.err")"
  [ "$(grep -c '^wrote ' "$out/none.out")" -ge 2 ] || fail "outputs: $(cat "$out/none.out")"
  ;;
full-disk)
  # issue 11: on a full disk, assemble replaced good outputs with truncated
  # ones (ffmpeg even exits 0 there). An output now replaces the old one only
  # once it is complete and verified. A small tmpfs plays the full disk.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --no-assemble --progress none >/dev/null 2>&1 \
    || fail "render exited $?"
  mkdir -p "$out/small" "$out/old"
  mount -t tmpfs -o size=64k flypath-test "$out/small" 2>"$out/mount.txt" \
    || { echo "SKIPPED: cannot mount a tmpfs ($(cat "$out/mount.txt"))"; exit 77; }
  trap 'umount "$out/small"' EXIT
  outputs=(--gif "$out/small/a.gif" --mp4 "$out/small/a.mp4" --sheet "$out/small/s.png" --progress none)
  "$flypath" assemble "$out/r" "${outputs[@]}" >"$out/1.txt" 2>&1 || fail "first assemble exited $? ($(cat "$out/1.txt"))"
  cp "$out/small/"* "$out/old/"
  free_kb=$(df -k --output=avail "$out/small" | tail -n 1)
  dd if=/dev/zero of="$out/small/filler" bs=1k count=$((free_kb - 4)) 2>/dev/null
  check_kept() {  # LOG PATTERN: the reason given, the old outputs byte for byte, no temporaries
    grep -q "$2" "$out/$1" || fail "no reason given: $(cat "$out/$1")"
    for f in a.gif a.mp4 s.png; do
      cmp -s "$out/old/$f" "$out/small/$f" || fail "$f was replaced on a full disk ($(cat "$out/$1"))"
    done
    ls -a "$out/small" | contains '\.tmp-' && fail "temporaries left: $(ls -a "$out/small")"
    return 0
  }
  command -v ffmpeg >/dev/null || { echo "SKIPPED: ffmpeg is not installed"; exit 77; }
  "$flypath" assemble "$out/r" "${outputs[@]}" >"$out/2.txt" 2>&1
  status=$?
  [ "$status" -eq 5 ] || fail "exit $status on a full disk, expected 5 ($(cat "$out/2.txt"))"
  check_kept 2.txt "No space left on device"
  grep -q "a.mp4 is not complete (a full disk?); the old file is kept" "$out/2.txt" \
    || fail "the MP4 (ffmpeg exits 0 on a full disk) was not caught: $(cat "$out/2.txt")"
  # OpenImageIO's GIF writer (no ffmpeg on PATH) is held to the same.
  mkdir -p "$out/empty-path"
  PATH="$out/empty-path" "$flypath" assemble "$out/r" --gif "$out/small/a.gif" --no-mp4 --no-sheet \
    --progress none >"$out/3.txt" 2>&1
  status=$?
  [ "$status" -eq 5 ] || fail "exit $status with OpenImageIO's GIF, expected 5 ($(cat "$out/3.txt"))"
  check_kept 3.txt "GIF check failed for .*a.gif: 10 frames written, [0-9] read back"
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
