#!/usr/bin/env bash
# Smaller refusals of the generators (ctest cli.generators.CASE): each case fails without
# its fix. Usage: cli_generators_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
source "$(dirname "$0")/cli_test_lib.sh"
path() {  # FILE SCENE FOV: two keys over SCENE with that fov
  cat >"$1" <<YAML
fps: 4
size: [32, 24]
scene: $2
keys:
  - {frame: 0, position: [0, 1, -6], look_at: [0, 0, 0], fov: $3}
  - {frame: 3, position: [3, 1, -5], look_at: [0, 0, 0], fov: $3}
YAML
}
case $case_name in
gltf-fps)  # a time beyond float32 is refused before it is written, not a bug (exit 70)
  path "$out/p.yaml" tiny.pov 60
  "$flypath" export "$out/p.yaml" --format gltf --fps 1e-40 --frame-offset 5 -o "$out/p.gltf" >"$out/1.txt" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "export --fps 1e-40 --frame-offset 5 exited $rc: $(cat "$out/1.txt")"
  grep -q "float32" "$out/1.txt" || fail "no float32 in: $(cat "$out/1.txt")"
  [ ! -e "$out/p.gltf" ] || fail "a glTF was written"
  ;;
wide-fov)  # Blender clamps a lens below 1 mm: 175 degrees is refused for Blender, not clamped
  path "$out/wide.yaml" tiny.pov 175
  path "$out/ok.yaml" tiny.pov 173
  "$flypath" export "$out/wide.yaml" --format blender -o "$out/wide.py" >"$out/1.txt" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "export of fov 175 exited $rc: $(cat "$out/1.txt")"
  grep -q "frame 0 has a field of view of 175 degrees.*below Blender's 1 mm minimum" "$out/1.txt" \
    || fail "message: $(cat "$out/1.txt")"
  "$flypath" export "$out/ok.yaml" --format blender -o "$out/ok.py" >"$out/2.txt" 2>&1 \
    || fail "export of fov 173 failed: $(cat "$out/2.txt")"
  printf 'BLENDER-v304' >"$out/scene.blend"
  path "$out/wide-blend.yaml" scene.blend 175
  "$flypath" emit "$out/wide-blend.yaml" -o "$out/e" >"$out/3.txt" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "emit of fov 175 for Blender exited $rc: $(cat "$out/3.txt")"
  # glTF keeps the fov as it is (no lens there).
  "$flypath" export "$out/wide.yaml" --format gltf -o "$out/wide.gltf" >"$out/4.txt" 2>&1 \
    || fail "glTF of fov 175 failed: $(cat "$out/4.txt")"
  ;;
check-blend-scene)  # check names a .blend scene instead of "(none named)"
  printf 'BLENDER-v304' >"$out/scene.blend"
  path "$out/p.yaml" scene.blend 60
  "$flypath" check "$out/p.yaml" >"$out/1.txt" 2>&1
  grep -qx "scene: .*scene.blend" "$out/1.txt" || fail "check says: $(grep scene "$out/1.txt")"
  ;;
blend-directory)  # a directory named x.blend is not called "not a .pov file"
  mkdir -p "$out/x.blend"
  path "$out/p.yaml" x.blend 60
  "$flypath" check "$out/p.yaml" >"$out/1.txt" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "check exited $rc: $(cat "$out/1.txt")"
  grep -q "scene 'x.blend' is a directory (.*), not a .blend file" "$out/1.txt" \
    || fail "check says: $(cat "$out/1.txt")"
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"
