#!/usr/bin/env bash
# `flypath check --clearance` from the command line:
# cli_clearance_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR (tests/cli_clearance.cmake).
source "$(dirname "$0")/cli_test_lib.sh"
gallery=$scenes/gallery.pov

# csv_check CSV PYTHON-EXPRESSION: every row (frame, time, distance, inside as floats,
# inside 0/1) satisfies the expression, which may use f, t, d, i.
csv_check() {
  /usr/bin/env python3 - "$1" "$2" <<'PY' || fail "$1 does not satisfy: $2"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows, "no rows"
for r in rows:
    f, t, d, i = float(r["frame"]), float(r["time"]), float(r["distance"]), int(r["inside"])
    assert eval(sys.argv[2]), r
PY
}

# write_wall_path FILE: linear to 0.2 from the gallery's east wall (its inner face x = 6)
# at t = 1, and back, looking at the wall (the path the wall, plot and commands cases use).
write_wall_path() {
  cat >"$1" <<YAML
fps: 4
size: [32, 24]
scene: $gallery
interpolation: {position: linear, orientation: slerp}
keys:
  - {time: 0, position: [3, 1.5, -4], look_at: [6, 1.5, -4]}
  - {time: 1, position: [5.8, 1.5, -4], look_at: [6, 1.5, -4]}
  - {time: 2, position: [3, 1.5, -4], look_at: [6, 1.5, -4]}
YAML
}

case $case_name in
  wall)
    # Linear to 0.2 from the east wall's inner face (x = 6) at t = 1, and back: the wall
    # is 6 - x away, everything else (floor 1.5 below, the ceiling, other walls) farther.
    need_povray
    write_wall_path "$out/wall.yaml"
    "$flypath" check "$out/wall.yaml" --clearance 0.3 --clearance-csv "$out/c.csv" >"$out/out.txt" 2>"$out/err.txt"
    rc=$?
    [ $rc = 1 ] || fail "a frame below the clearance is exit $rc, not 1: $(cat "$out/err.txt")"
    contains -F "wall.yaml: clearance below 0.3: frames 4-4 (1.000-1.000 s): nearest surface 0.2000 at frame 4 (1.000 s); between key 1 (line 7) and key 2 (line 8)" <"$out/out.txt" ||
      fail "report: $(cat "$out/out.txt")"
    contains -F "clearance: 41 points (every frame and 4 between), nearest surface 0.2000; 1 run below 0.3" <"$out/out.txt" ||
      fail "summary: $(cat "$out/out.txt")"
    # Every point within 1 cm of the analytic distance: x = 3 + 2.8 t out, back after t = 1,
    # the wall 6 - x away, the floor 1.5 below.
    csv_check "$out/c.csv" "abs(d - min(1.5, 6 - (3 + 2.8 * (t if t <= 1 else 2 - t)))) < 0.01 and i == 0"
    [ "$(wc -l <"$out/c.csv")" = 42 ] || fail "clearance.csv has not 41 rows"
    ;;
  through-wall)
    # Straight through the east wall (x from 6 to 6.3) and out into the open.
    need_povray
    cat >"$out/through.yaml" <<YAML
fps: 4
size: [32, 24]
scene: $gallery
interpolation: {position: linear, orientation: slerp}
keys:
  - {time: 0, position: [4, 1.5, -4], quaternion: [1, 0, 0, 0]}
  - {time: 2, position: [8, 1.5, -4], quaternion: [1, 0, 0, 0]}
YAML
    "$flypath" check "$out/through.yaml" --clearance 0.1 --clearance-csv "$out/c.csv" >"$out/out.txt" 2>"$out/err.txt"
    [ $? = 1 ] || fail "through a wall is not exit 1: $(cat "$out/err.txt")"
    contains -F "inside an object" <"$out/out.txt" || fail "no 'inside': $(cat "$out/out.txt")"
    # x = 4 + 2t: inside the wall for 6 < x < 6.3, i.e. 1 < t < 1.15
    # (the two points on the wall's faces, t = 1 and 1.15, may fall either way)
    csv_check "$out/c.csv" "abs(t - 1) < 1e-9 or abs(t - 1.15) < 1e-9 or (i == 1) == (1.0 < t < 1.15)"
    ;;
  moving)
    # A straight path along z through the origin at t = 1 while a ball moves along x
    # through it (tests/data/clearance/moving.pov): surface distance 4 sqrt(2) |t - 1| - 0.25.
    need_povray
    cat >"$out/moving.yaml" <<YAML
fps: 10
size: [32, 24]
scene: $data/clearance/moving.pov
interpolation: {position: linear, orientation: slerp}
keys:
  - {time: 0, position: [0, 1, -4], quaternion: [1, 0, 0, 0]}
  - {time: 2, position: [0, 1, 4], quaternion: [1, 0, 0, 0]}
YAML
    "$flypath" check "$out/moving.yaml" --clearance 0.5 --clearance-steps 1 --clearance-csv "$out/c.csv" -v >"$out/out.txt" 2>"$out/err.txt"
    [ $? = 1 ] || fail "the crossing ball is not reported: $(cat "$out/out.txt" "$out/err.txt")"
    contains -F "the scene uses time" <"$out/err.txt" || fail "not probed at each clock: $(cat "$out/err.txt")"
    [ "$(grep -c 'clearance below 0.5' "$out/out.txt")" = 1 ] || fail "not one run: $(cat "$out/out.txt")"
    contains -F "clearance below 0.5: frames 9-11 (0.900-1.100 s)" <"$out/out.txt" ||
      fail "the run is not at t = 1: $(cat "$out/out.txt")"
    # Where the ball is farther than the fan resolves (docs/clearance.md: a ball of radius
    # 0.25 is always seen within 0.25 / sin 13.8 degrees of its centre) no ray may meet it.
    csv_check "$out/c.csv" "i == 1 or abs(d - (4 * math.sqrt(2) * abs(t - 1) - 0.25)) < 0.01 or (d == math.inf and 4 * math.sqrt(2) * abs(t - 1) > 0.25 / math.sin(math.radians(13.8)))"
    ;;
  open)
    # The middle of the room at eye height, not turning (no judder warning): nothing within
    # 0.3, exit 0.
    need_povray
    cat >"$out/open.yaml" <<YAML
fps: 4
size: [32, 24]
scene: $gallery
keys:
  - {time: 0, position: [0, 1.6, -6], quaternion: [1, 0, 0, 0]}
  - {time: 1, position: [1, 1.8, -3], quaternion: [1, 0, 0, 0]}
YAML
    "$flypath" check "$out/open.yaml" --clearance 0.3 >"$out/out.txt" 2>"$out/err.txt" ||
      fail "a clear path is exit $?: $(cat "$out/out.txt" "$out/err.txt")"
    contains -F "no frame below 0.3" <"$out/out.txt" || fail "summary: $(cat "$out/out.txt")"
    ;;
  plot)
    # check --plot with --clearance: the map with the close stretch, the clearance curve
    # below it, in one PNG (800 wide; the map 640 high, the curve 420).
    need_povray
    write_wall_path "$out/wall.yaml"
    rm -f "$out/map.png"
    "$flypath" check "$out/wall.yaml" --clearance 0.3 --plot "$out/map.png" >"$out/out.txt" 2>"$out/err.txt"
    rc=$?
    [ $rc = 1 ] || fail "exit $rc, not 1: $(cat "$out/err.txt")"
    expect_last "$out/out.txt" "wrote the map of the path and its clearance curve to $out/map.png"
    size=$(/usr/bin/env python3 -c 'import struct, sys
head = open(sys.argv[1], "rb").read(24)
assert head[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
print("%dx%d" % struct.unpack(">II", head[16:24]))' "$out/map.png") || fail "map.png is not a PNG"
    [ "$size" = 800x1060 ] || fail "map.png is $size, not 800x1060 (map and curve)"
    # Without --clearance, the map alone, as before.
    "$flypath" check "$out/wall.yaml" --plot "$out/map-only.png" >"$out/out.txt" 2>&1
    size=$(/usr/bin/env python3 -c 'import struct, sys
print("%dx%d" % struct.unpack(">II", open(sys.argv[1], "rb").read(24)[16:24]))' "$out/map-only.png")
    [ "$size" = 800x640 ] || fail "map-only.png is $size, not 800x640"
    ;;
  commands)
    # render and compare --clearance: measured before the frames, reported, the CSV in
    # the report folder, the curve under compare's map; never per --chunk-size task.
    need_povray
    write_wall_path "$out/wall.yaml"
    "$flypath" compare "$out/wall.yaml" --modes squad,euler --no-render -o "$out/cmp" --clearance 0.3 >"$out/out.txt" 2>"$out/err.txt" ||
      fail "compare --clearance is exit $?: $(cat "$out/err.txt")"
    contains -F "clearance: 41 points (every frame and 4 between), nearest surface 0.2000; 1 run below 0.3" <"$out/out.txt" ||
      fail "compare's clearance summary: $(cat "$out/out.txt")"
    [ "$(head -1 "$out/cmp/report/clearance.csv")" = frame,time,distance,inside ] &&
      [ "$(wc -l <"$out/cmp/report/clearance.csv")" = 42 ] || fail "compare's clearance.csv"
    size=$(/usr/bin/env python3 -c 'import struct, sys
print("%dx%d" % struct.unpack(">II", open(sys.argv[1], "rb").read(24)[16:24]))' "$out/cmp/report/path_map.png")
    [ "$size" = 800x1060 ] || fail "compare's path_map.png is $size, not the map and the curve"
    contains -F '"clearance":{"distance":[' <"$out/cmp/report/report-data.js" ||
      fail "the compare page has no clearance data"
    "$flypath" render "$out/wall.yaml" -o "$out/r" --frames 0 --chunk-size 1 --chunk-index 0 --clearance 0.3 >"$out/out.txt" 2>"$out/err.txt"
    rc=$?
    [ $rc = 2 ] || fail "render --clearance --chunk-size is exit $rc, not 2"
    contains -F "run it once (flypath check --clearance)" <"$out/err.txt" || fail "message: $(cat "$out/err.txt")"
    [ ! -e "$out/r" ] || fail "the refused render made its OUTDIR"
    "$flypath" render "$out/wall.yaml" -o "$out/r" --frames 0 --clearance-steps 2 >"$out/out.txt" 2>"$out/err.txt"
    [ $? = 2 ] || fail "--clearance-steps without --clearance is not exit 2"
    ;;
  no-geometry)
    need_povray
    cp "$data/render/tiny.pov" "$data/render/tiny_parts.inc" "$out/"
    printf 'fps: 4\nscene: tiny.pov\nkeys:\n  - {time: 0, position: [0, 1, -5], quaternion: [1, 0, 0, 0]}\n  - {time: 1, position: [1, 1, -5], quaternion: [1, 0, 0, 0]}\n' >"$out/tiny.yaml"
    mkdir "$out/tmp"
    TMPDIR=$out/tmp "$flypath" check "$out/tiny.yaml" --clearance 0.3 >"$out/out.txt" 2>"$out/err.txt"
    [ $? = 2 ] || fail "a scene without flypath_geometry is not exit 2"
    contains -F "tiny.pov declares no flypath_geometry" <"$out/err.txt" || fail "message: $(cat "$out/err.txt")"
    ls "$out/tmp" | contains -E "^flypath-clearance-" && fail "a probe folder was left in TMPDIR"
    ;;
  unprobeable)
    # No scene, a .blend Blender cannot read, no Blender, no povray: clear errors, no probe.
    printf 'fps: 4\nkeys:\n  - {time: 0, position: [0, 1, -5], quaternion: [1, 0, 0, 0]}\n  - {time: 1, position: [1, 1, -5], quaternion: [1, 0, 0, 0]}\n' >"$out/none.yaml"
    "$flypath" check "$out/none.yaml" --clearance 0.3 >/dev/null 2>"$out/err.txt"
    [ $? = 2 ] || fail "no scene is not exit 2"
    contains -F "needs the path's scene" <"$out/err.txt" || fail "message: $(cat "$out/err.txt")"
    printf 'BLENDER-v304' >"$out/s.blend"
    printf 'fps: 4\nscene: s.blend\nkeys:\n  - {time: 0, position: [0, 1, -5], quaternion: [1, 0, 0, 0]}\n  - {time: 1, position: [1, 1, -5], quaternion: [1, 0, 0, 0]}\n' >"$out/blend.yaml"
    # A .blend goes to Blender (tests/blender_clearance_test.cpp probes real ones): one it
    # cannot read is bad input, a missing Blender exit 4.
    if command -v blender >/dev/null; then
      "$flypath" check "$out/blend.yaml" --clearance 0.3 >/dev/null 2>"$out/err.txt"
      [ $? = 2 ] || fail "a .blend Blender cannot read is not exit 2: $(cat "$out/err.txt")"
      contains -F "s.blend: Blender cannot read it as a .blend file" <"$out/err.txt" ||
        fail "message: $(cat "$out/err.txt")"
    fi
    "$flypath" check "$out/blend.yaml" --clearance 0.3 --blender "$out/no-blender" >/dev/null 2>"$out/err.txt"
    [ $? = 4 ] || fail "a missing Blender is not exit 4: $(cat "$out/err.txt")"
    cp "$data/render/tiny.pov" "$data/render/tiny_parts.inc" "$out/"
    printf 'fps: 4\nscene: tiny.pov\nkeys:\n  - {time: 0, position: [0, 1, -5], quaternion: [1, 0, 0, 0]}\n  - {time: 1, position: [1, 1, -5], quaternion: [1, 0, 0, 0]}\n' >"$out/tiny.yaml"
    "$flypath" check "$out/tiny.yaml" --clearance 0.3 --povray "$out/no-povray" >/dev/null 2>"$out/err.txt"
    [ $? = 4 ] || fail "a missing povray is not exit 4: $(cat "$out/err.txt")"
    "$flypath" check "$out/tiny.yaml" --clearance-csv "$out/c.csv" >/dev/null 2>"$out/err.txt"
    [ $? = 2 ] || fail "--clearance-csv without --clearance is not exit 2"
    ;;
  *) fail "unknown case $case_name" ;;
esac
exit 0
