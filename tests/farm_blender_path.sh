# Sourced by the farm tests (farm_test.sh, slurm_test.sh): defines
# write_blender_path DIR SOURCE_DIR, which writes DIR/markers.blend
# (scenes/markers.pov's balls, by scenes/markers_blend.py: one Blender run,
# about 3.5 s) and DIR/eight.yaml, 8 frames over it at 32x24. Calls fail.
write_blender_path() {  # DIR SOURCE_DIR
  blender -b --factory-startup --python "$2/scenes/markers_blend.py" -- \
    "$2/scenes/markers.pov" "$1/markers.blend" >"$1/markers_blend.log" 2>&1 \
    || fail "markers_blend.py failed: $(tail -5 "$1/markers_blend.log")"
  cat >"$1/eight.yaml" <<'YAML'
fps: 8
size: [32, 24]
scene: markers.blend
keys:
  - {frame: 0, position: [0, 1.2, -8], look_at: [0, 1, 0]}
  - {frame: 7, position: [5, 2, -5], look_at: [0, 1, 0]}
YAML
}
