#!/usr/bin/env bash
# `flypath render` of a .blend scene interrupted by SIGINT (ctest: cli_blender_render_interrupt):
# exit 130, no temporaries left, the frames Blender finished kept and whole, and the next
# run renders only the rest. Exits 77 (skipped) without Blender.
# Usage: cli_blender_render_test.sh FLYPATH SOURCE_DIR OUTPUT_DIR
set -uo pipefail
flypath=$1
source_dir=$2
out=$3/cli_blender_render
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v blender >/dev/null || { echo "SKIPPED: blender is not installed"; exit 77; }
rm -rf "$out"
mkdir -p "$out"
bash "$source_dir/tests/markers_blend.sh" "$source_dir" "$out/markers.blend" \
  || fail "no markers.blend (tests/markers_blend.sh)"
cat >"$out/path.yaml" <<YAML
fps: 20
size: [64, 48]
scene: markers.blend
keys:
  - {time: 0, position: [0, 1.2, -8], look_at: [0, 1, 0]}
  - {time: 2, position: [5, 2, -5], look_at: [0, 1, 0]}
YAML
# One Blender process renders all 41 frames in one run; stop it after its second frame.
"$flypath" render "$out/path.yaml" -o "$out/r" -j 1 --no-assemble --progress lines \
  >"$out/1.txt" 2>&1 &
pid=$!
for _ in $(seq 1 3000); do
  [ "$(ls "$out/r/frames" 2>/dev/null | grep -c '^frame_[0-9]*\.png$')" -ge 2 ] && break
  sleep 0.01
done
kept=$(ls "$out/r/frames" 2>/dev/null | grep -c '^frame_[0-9]*\.png$')
[ "$kept" -ge 2 ] || fail "no frames after 30 s: $(cat "$out/1.txt")"
kill -INT "$pid"
wait "$pid"
status=$?
[ "$status" -eq 130 ] || fail "interrupted render exited $status, expected 130: $(cat "$out/1.txt")"
grep -q '\.tmp-' <<<"$(ls "$out/r/frames")" && fail "temporaries left: $(ls "$out/r/frames")"
kept=$(ls "$out/r/frames" | grep -c '^frame_[0-9]*\.png$')
[ "$kept" -lt 41 ] || fail "every frame finished before the interrupt: nothing was tested"
grep -qx "rendered $kept, skipped 0, failed 0" <<<"$(tail -n 1 "$out/1.txt")" \
  || fail "summary '$(tail -n 1 "$out/1.txt")' with $kept frames kept"
grep -q "interrupted" "$out/1.txt" || fail "no word about the interruption"
"$flypath" render "$out/path.yaml" -o "$out/r" --no-assemble >"$out/2.txt" 2>&1 \
  || fail "resume exited $?: $(cat "$out/2.txt")"
grep -qx "rendered $((41 - kept)), skipped $kept, failed 0" <<<"$(tail -n 1 "$out/2.txt")" \
  || fail "resume summary '$(tail -n 1 "$out/2.txt")' after $kept kept frames"
echo "interrupted after $kept of 41 frames; the resume rendered the other $((41 - kept))"

# flypath emit of the same path: the camera script, the poses and a render.sh whose frames
# are the render's, pixel for pixel.
"$flypath" emit "$out/path.yaml" -o "$out/e" --frames 0-3 >"$out/emit.txt" 2>&1 \
  || fail "emit exited $?: $(cat "$out/emit.txt")"
[ -f "$out/e/camera.py" ] || fail "emit wrote no camera.py"
[ -x "$out/e/render.sh" ] || fail "emit wrote no executable render.sh"
"$out/e/render.sh" >"$out/e.log" 2>&1 || fail "render.sh exited $?: $(tail -5 "$out/e.log")"
for f in 0000 0003; do
  cmp -s "$out/e/frames/frame_$f.png" "$out/r/frames/frame_$f.png" \
    || idiff -fail 0 "$out/e/frames/frame_$f.png" "$out/r/frames/frame_$f.png" >/dev/null \
    || fail "emit's frame $f differs from render's"
done
echo "emit's render.sh drew frames 0 and 3 as render did"

# flypath compare renders each mode with Blender the same way; panels and report as ever.
cat >"$out/short.yaml" <<YAML
fps: 2
size: [64, 48]
scene: markers.blend
keys:
  - {time: 0, position: [0, 1.2, -8], euler: {order: YXZ, degrees: [0, 10, 0]}}
  - {time: 1, position: [3, 2, -6], euler: {order: YXZ, degrees: [-60, 40, 30]}}
YAML
"$flypath" compare "$out/short.yaml" --modes squad,euler -o "$out/c" --no-mp4 >"$out/compare.txt" 2>&1 \
  || fail "compare exited $?: $(tail -5 "$out/compare.txt")"
for f in squad/frames/frame_0001.png euler/frames/frame_0001.png compare_sheet.png; do
  [ -f "$out/c/$f" ] || fail "compare wrote no $f"
done
grep -q "^euler " "$out/compare.txt" || fail "no summary row for euler: $(cat "$out/compare.txt")"
echo "compare rendered both modes with Blender"
