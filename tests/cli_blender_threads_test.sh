#!/usr/bin/env bash
# --threads N of a .blend reaches Blender as `-t N` (issue 13), from `flypath render`
# (case threads, ctest cli_blender_threads) and from `flypath emit`'s render.sh (case
# emit, ctest cli_blender_emit_threads). A wrapper given with --blender logs its
# arguments and execs Blender. Exits 77 (skipped) without Blender.
# Usage: cli_blender_threads_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
. "$(dirname "$0")/cli_test_lib.sh"

if [ "$case_name" = emit ]; then
  # The script first, which needs no Blender: emit writes the command line render runs,
  # -t included (--threads, default 1), with the program as --blender names it.
  for threads in 3 default; do
    opt=(--threads "$threads") expect=$threads
    [ "$threads" = default ] && opt=() expect=1
    "$flypath" emit "$data/../blender/needs_blender.yaml" -o "$out/read-$threads" "${opt[@]}" \
      --blender /opt/b/blender >"$out/read-$threads.txt" 2>&1 \
      || fail "emit ${opt[*]} exited $?: $(cat "$out/read-$threads.txt")"
    grep -q "^/opt/b/blender -b -t $expect --factory-startup -Y .*/placeholder\.blend'\\? --python blender/render_frames\.py -- blender/chunk_[0-9-]*\.txt workbench 16 64 48$" \
      "$out/read-$threads/render.sh" \
      || fail "emit ${opt[*]}: no Blender line with -t $expect in: $(cat "$out/read-$threads/render.sh")"
  done
fi
need_blender
markers_blend "$out/markers.blend"
cat >"$out/blender-logging" <<SH
#!/bin/sh
echo "\$*" >>"$out/argv.txt"
exec "$(command -v blender)" "\$@"
SH
chmod +x "$out/blender-logging"
cat >"$out/path.yaml" <<YAML
fps: 4
size: [32, 24]
scene: markers.blend
keys:
  - {time: 0, position: [0, 1.2, -8], look_at: [0, 1, 0]}
  - {time: 1.75, position: [5, 2, -5], look_at: [0, 1, 0]}
YAML
if [ "$case_name" = emit ]; then
  # Then the script run by Blender: -t 2 reaches it, and frames 1 and 2 (of 8) are written.
  "$flypath" emit "$out/path.yaml" -o "$out/e" --frames 1-2 --threads 2 \
    --blender "$out/blender-logging" >"$out/emit.txt" 2>&1 || fail "emit exited $?: $(cat "$out/emit.txt")"
  "$out/e/render.sh" >"$out/e.log" 2>&1 || fail "render.sh exited $?: $(tail -5 "$out/e.log")"
  [ "$(grep -c -- '--python' "$out/argv.txt")" -eq 1 ] || fail "not one Blender process: $(cat "$out/argv.txt")"
  grep -- '--python' "$out/argv.txt" | contains '^-b -t 2 --factory-startup ' \
    || fail "render.sh did not run Blender with -t 2: $(cat "$out/argv.txt")"
  [ "$(ls "$out/e/frames")" = "$(printf 'frame_0001.png\nframe_0002.png')" ] \
    || fail "render.sh wrote frames '$(ls "$out/e/frames")', expected frame_0001.png and frame_0002.png"
  for f in 1 2; do
    oiiotool --info "$out/e/frames/frame_000$f.png" | contains ' 32 x  *24' \
      || fail "frame $f is not a 32x24 image: $(oiiotool --info "$out/e/frames/frame_000$f.png" 2>&1)"
  done
  echo "emit's render.sh ran Blender with -t 2 and wrote frames 1 and 2"
  exit 0
fi
"$flypath" render "$out/path.yaml" -o "$out/r" -j 2 --threads 1 --no-assemble \
  --blender "$out/blender-logging" >"$out/1.txt" 2>&1 || fail "render exited $?: $(cat "$out/1.txt")"
tail -n 1 "$out/1.txt" | contains -x "rendered 8, skipped 0, failed 0" \
  || fail "summary '$(tail -n 1 "$out/1.txt")'"
# The render processes (not the --version the identity asks for), each one's -t value.
threads=$(grep -- '--python' "$out/argv.txt" | sed -n 's/^-b -t \([0-9]*\) .*/\1/p' | sort -n | tr '\n' ' ')
[ "$(grep -c -- '--python' "$out/argv.txt")" -eq 2 ] || fail "not two Blender processes: $(cat "$out/argv.txt")"
set -- $threads
[ "$1" = 1 ] && [ "$2" -ge 1 ] && [ "$2" -le "$(nproc)" ] \
  || fail "-t values '$threads', expected 1 and at most $(nproc): $(cat "$out/argv.txt")"
echo "Blender ran with -t $threads"
