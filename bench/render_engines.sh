#!/usr/bin/env bash
# Times `flypath render` of one 25-frame path at 320x240 over scenes/markers.pov with
# POV-Ray and over the same balls as a .blend (scenes/markers_blend.py) with Blender's
# Workbench, EEVEE and Cycles (16 samples), each forced to render every frame, no
# assembly. Prints wall and CPU seconds per renderer (README, "Blender").
# Usage: bench/render_engines.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
flypath=${1:-$here/build/release}/bin/flypath
tmp=$(mktemp -d /tmp/flypath-engines.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
blender -b --factory-startup --python "$here/scenes/markers_blend.py" -- \
    "$here/scenes/markers.pov" "$tmp/markers.blend" >"$tmp/build.log" 2>&1
cat >"$tmp/path.yaml" <<YAML
fps: 12
size: [320, 240]
scene: {povray: $here/scenes/markers.pov, blender: $tmp/markers.blend}
keys:
  - {time: 0, position: [0, 1.2, -8], look_at: [0, 1, 0], fov: 40}
  - {time: 1, position: [4, 3, -6], look_at: [0, 1, 0], fov: 55}
  - {time: 2, position: [6, 1, 0], look_at: [0, 1, 0], fov: 45}
YAML
printf '%-22s %8s %8s\n' renderer wall_s cpu_s
run() {
    local name=$1; shift
    /usr/bin/time -f '%e %U %S' -o "$tmp/time" \
        "$flypath" render "$tmp/path.yaml" -o "$tmp/out-$name" --force --no-assemble \
        --progress none "$@" >"$tmp/$name.log" 2>&1
    read -r wall user sys <"$tmp/time"
    printf '%-22s %8s %8.2f   %s\n' "$name" "$wall" "$(awk "BEGIN { print $user + $sys }")" \
        "$(tail -1 "$tmp/$name.log")"
}
run povray --renderer povray
run blender-workbench --renderer blender --engine workbench
run blender-eevee --renderer blender --engine eevee --samples 16
run blender-cycles --renderer blender --engine cycles --samples 16
