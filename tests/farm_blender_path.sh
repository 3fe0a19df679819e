# Sourced by the farm tests (farm_test.sh, slurm_test.sh): defines
# write_blender_path DIR SOURCE_DIR, which writes DIR/markers.blend
# (scenes/markers.pov's balls: the fixture's copy, tests/markers_blend.sh) and
# DIR/eight.yaml, 8 frames over it at 32x24. Calls fail.
write_blender_path() {  # DIR SOURCE_DIR
  bash "$2/tests/markers_blend.sh" "$2" "$1/markers.blend" || fail "no markers.blend in $1"
  cat >"$1/eight.yaml" <<'YAML'
fps: 8
size: [32, 24]
scene: markers.blend
keys:
  - {frame: 0, position: [0, 1.2, -8], look_at: [0, 1, 0]}
  - {frame: 7, position: [5, 2, -5], look_at: [0, 1, 0]}
YAML
}
