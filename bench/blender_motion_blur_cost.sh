#!/usr/bin/env bash
# The render cost of motion blur with Blender (docs/blender.md, "Motion blur"): frames
# 0-11 of paths/markers_orbit.yaml over scenes/gallery_blend.py's gallery, 320x240, rendered
# by `flypath render` into fresh OUTDIRs per engine as
#   (a) sharp frames (shutter 0), and
#   (b) motion-blurred frames, `shutter: 0.5`, `motion_samples: N` (Cycles and EEVEE: the
#       engine's own motion blur over the camera's N keys; Workbench: N sub-frames averaged),
# alternating within each run. CPU is user + system time of flypath and every Blender it
# waited for (CPU-seconds: the machine is shared), per output frame, start-ups included
# (two Blender processes a run); the last column is (b) - (a) per frame, which they cancel from.
#
# Usage: bench/blender_motion_blur_cost.sh [--flypath BIN] [--samples N] [--render-samples S]
#                                          [--engines "cycles eevee workbench"] [--runs R]
#                                          [--work DIR]
set -euo pipefail
cd "$(dirname "$0")/.."

flypath=build/release/bin/flypath
samples=8
render_samples=16
engines="cycles eevee workbench"
runs=1
work=build/bench/blender_motion_blur_cost
while [ $# -gt 0 ]; do
  case "$1" in
    --flypath) flypath=$2; shift 2 ;;
    --samples) samples=$2; shift 2 ;;
    --render-samples) render_samples=$2; shift 2 ;;
    --engines) engines=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "blender_motion_blur_cost: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
command -v blender >/dev/null || { echo "blender_motion_blur_cost: blender is missing" >&2; exit 4; }
[ -x "$flypath" ] || { echo "blender_motion_blur_cost: $flypath is not built" >&2; exit 2; }
flypath=$(realpath "$flypath")
mkdir -p "$work"
work=$(realpath "$work")
frames=12
if [ ! -f "$work/gallery.blend" ]; then
  blender -b --factory-startup --python scenes/gallery_blend.py -- "$work/gallery.blend" \
    >"$work/gallery_blend.log" 2>&1
fi
for shutter in 0 0.5; do
  sed -e "s|^scene: .*|scene: gallery.blend|" paths/markers_orbit.yaml >"$work/orbit_$shutter.yaml"
  [ "$shutter" = 0 ] || printf 'shutter: %s\nmotion_samples: %s\n' "$shutter" "$samples" \
    >>"$work/orbit_$shutter.yaml"
done

# timed OUT CMD...: sets cpu (user + sys of CMD and its waited-for children).
timed() {
  local out=$1; shift
  local TIMEFORMAT='%R %U %S' status=0
  { time "$@" >"$out" 2>&1 || status=$?; } 2>"$work/time.txt"
  [ "$status" -eq 0 ] || { echo "blender_motion_blur_cost: failed ($status): $* (see $out)" >&2; exit 1; }
  read -r _ user sys <"$work/time.txt"
  cpu=$(awk -v u="$user" -v s="$sys" -v n="$frames" 'BEGIN { printf "%.3f", (u + s) / n }')
}

echo "engine | run | sharp CPU-s/frame | shutter 0.5, $samples samples, CPU-s/frame | ratio | difference per frame"
for engine in $engines; do
  for run in $(seq "$runs"); do
    for shutter in 0 0.5; do
      rm -rf "$work/out_${engine}_$shutter"
      timed "$work/log_${engine}_$shutter.txt" "$flypath" render "$work/orbit_$shutter.yaml" \
        -o "$work/out_${engine}_$shutter" --frames "0-$((frames - 1))" --no-assemble \
        --no-report --progress none --engine "$engine" --samples "$render_samples"
      eval "cpu_$( [ "$shutter" = 0 ] && echo sharp || echo blurred )=$cpu"
    done
    # shellcheck disable=SC2154
    awk -v e="$engine" -v r="$run" -v a="$cpu_sharp" -v b="$cpu_blurred" \
      'BEGIN { printf "%s | %d | %.3f | %.3f | %.2f | %.3f\n", e, r, a, b, b / a, b - a }'
  done
done
