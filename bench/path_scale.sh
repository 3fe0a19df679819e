#!/usr/bin/env bash
# Path scale (issue 12): `flypath check` and `sample` on a path of many keys,
# `sample` of a one-hour path at 240 fps (memory must not grow with the
# frames), and `render` planning of a million-frame path with --frames
# selecting three (without, then with the report page). Prints wall time, CPU time (user + system: on a shared
# machine the wall time grows with the load, the CPU time much less) and peak
# RSS of each (GNU time -v), and the time yaml-cpp's parser alone takes over
# the long path (bench/yaml_scan_time.cpp, when built): the floor under check's
# and sample's.
#
# Usage: bench/path_scale.sh [--flypath BIN] [--keys N] [--work DIR]
set -euo pipefail
cd "$(dirname "$0")/.."

flypath=build/release/bin/flypath
keys=100000
work=build/bench/path_scale
while [ $# -gt 0 ]; do
  case "$1" in
    --flypath) flypath=$2; shift 2 ;;
    --keys) keys=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "path_scale: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$flypath" ] || { echo "path_scale: $flypath is not built" >&2; exit 2; }
mkdir -p "$work"
work=$(realpath "$work")

python3 bench/make_long_path.py "$keys" "$work/long.yaml"
cat >"$work/hour.yaml" <<'YAML'
fps: 240
keys:
  - {time: 0, position: [0, 1, -6], look_at: [0, 0, 0]}
  - {time: 1800, position: [6, 1, 0], look_at: [0, 0, 0]}
  - {time: 3600, position: [0, 1, 6], look_at: [0, 0, 0]}
YAML
cp tests/data/render/tiny.pov tests/data/render/tiny_parts.inc "$work/"
cat >"$work/million.yaml" <<'YAML'
fps: 24
size: [32, 24]
scene: tiny.pov
keys:
  - {time: 0, position: [0, 1, -6], look_at: [0, 0, 0]}
  - {time: 20000, position: [6, 1, 0], look_at: [0, 0, 0]}
  - {time: 41666.625, position: [0, 1, 6], look_at: [0, 0, 0]}
YAML

# measure NAME CMD...: wall and CPU seconds and peak RSS of CMD (its output discarded).
measure() {
  local name=$1; shift
  /usr/bin/time -v "$@" >/dev/null 2>"$work/time.txt" || true
  local wall cpu rss
  wall=$(grep 'Elapsed (wall clock)' "$work/time.txt" | awk '{ print $NF }')
  cpu=$(awk -F': ' '/User time|System time/ { s += $2 } END { printf "%.2f", s }' "$work/time.txt")
  rss=$(grep 'Maximum resident set size' "$work/time.txt" | awk '{ print $NF }')
  echo "| $name | $wall | $cpu s | $((rss / 1024)) MB |"
}

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
scan=$(dirname "$flypath")/yaml_scan_time
if [ -x "$scan" ]; then
  echo "yaml-cpp's parser alone over $keys keys: $("$scan" "$work/long.yaml")"
fi
echo "| command | wall (m:ss) | CPU | peak RSS |"
echo "| --- | --- | --- | --- |"
measure "check, $keys keys" "$flypath" check "$work/long.yaml"
measure "sample, $keys keys" "$flypath" sample "$work/long.yaml"
measure "sample, 1 h at 240 fps (864,001 frames)" "$flypath" sample "$work/hour.yaml"
measure "sample, the same at 24 fps (86,401 frames)" "$flypath" sample "$work/hour.yaml" --fps 24
rm -rf "$work/m"
measure "render, 1,000,000 frames, --frames 0,500000,999999, --no-report" "$flypath" render \
  "$work/million.yaml" -o "$work/m" --frames 0,500000,999999 --no-assemble --no-report \
  --progress none
# The report page (index.html, its motion plots and tables) covers every frame of the path.
rm -rf "$work/m"
measure "the same with the report page" "$flypath" render \
  "$work/million.yaml" -o "$work/m" --frames 0,500000,999999 --no-assemble --progress none
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
