#!/usr/bin/env bash
# `flypath render --threads N` of a .blend reaches Blender as `-t N` (ctest:
# cli_blender_threads): a wrapper given with --blender logs its arguments and execs
# Blender. -j 2 --threads 1 over 8 frames starts two processes of 4 frames: the first
# with one thread, the second (the last wave, render_runner.cpp) with a thread per CPU
# flypath may use (nproc, or fewer under a cgroup CPU quota). Exits 77 (skipped) without
# Blender.
# Usage: cli_blender_threads_test.sh threads FLYPATH DATA_DIR OUTPUT_DIR
. "$(dirname "$0")/cli_test_lib.sh"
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
"$flypath" render "$out/path.yaml" -o "$out/r" -j 2 --threads 1 --no-assemble \
  --blender "$out/blender-logging" >"$out/1.txt" 2>&1 || fail "render exited $?: $(cat "$out/1.txt")"
tail -n 1 "$out/1.txt" | grep -qx "rendered 8, skipped 0, failed 0" \
  || fail "summary '$(tail -n 1 "$out/1.txt")'"
# The render processes (not the --version the identity asks for), each one's -t value.
threads=$(grep -- '--python' "$out/argv.txt" | sed -n 's/^-b -t \([0-9]*\) .*/\1/p' | sort -n | tr '\n' ' ')
[ "$(grep -c -- '--python' "$out/argv.txt")" -eq 2 ] || fail "not two Blender processes: $(cat "$out/argv.txt")"
set -- $threads
[ "$1" = 1 ] && [ "$2" -ge 1 ] && [ "$2" -le "$(nproc)" ] \
  || fail "-t values '$threads', expected 1 and at most $(nproc): $(cat "$out/argv.txt")"
echo "Blender ran with -t $threads"
