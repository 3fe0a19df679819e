#!/usr/bin/env bash
# `flypath check --clearance` (issue 25's goal: paths/flythrough.yaml on scenes/gallery.pov,
# 241 frames and 4 points between frames, within 15 s on 2 cores): wall time, CPU time of
# flypath and its renderer processes (user + system) and peak RSS, RUNS times (default 3).
# With --renderer blender, the same path through the Blender gallery (scenes/gallery_blend.py,
# built into a temporary folder): scene.ray_cast in Blender processes instead of povray.
#
# Usage: bench/clearance.sh [--flypath BIN] [--runs N] [--steps K] [--renderer povray|blender]
set -euo pipefail
cd "$(dirname "$0")/.."

flypath=build/release/bin/flypath
runs=3
steps=4
renderer=povray
while [ $# -gt 0 ]; do
  case "$1" in
    --flypath) flypath=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --renderer) renderer=$2; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "clearance: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$flypath" ] || { echo "clearance: $flypath is not built" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "clearance: needs GNU time (apt-get install time)" >&2; exit 2; }
path=paths/flythrough.yaml
case $renderer in
  povray)
    command -v povray >/dev/null || { echo "clearance: povray is missing" >&2; exit 4; } ;;
  blender)
    command -v blender >/dev/null || { echo "clearance: blender is missing" >&2; exit 4; }
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    blender -b --factory-startup --python scenes/gallery_blend.py -- "$work/gallery.blend" >"$work/blend.log" 2>&1 ||
      { echo "clearance: scenes/gallery_blend.py failed: $(tail -3 "$work/blend.log")" >&2; exit 1; }
    sed "s|^scene: .*|scene: $work/gallery.blend|" paths/flythrough.yaml >"$work/flythrough.yaml"
    path=$work/flythrough.yaml ;;
  *) echo "clearance: --renderer is povray or blender" >&2; exit 2 ;;
esac
echo "clearance ($renderer): $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
for ((run = 1; run <= runs; run++)); do
  out=$(mktemp)
  /usr/bin/time -f "%e %U %S %M" -o "$out.time" \
    "$flypath" check "$path" --clearance 0.3 --clearance-steps "$steps" -q >"$out" 2>&1 || true
  # GNU time writes "Command exited with non-zero status 1" first when check reports a run.
  read -r wall user sys rss < <(tail -n 1 "$out.time")
  echo "run $run: wall $wall s, CPU $(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }') s, peak RSS $((rss / 1024)) MB: $(tail -n 1 "$out")"
  rm -f "$out" "$out.time"
done
