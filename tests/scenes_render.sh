#!/bin/sh
# Renders one scene at 64x48 twice: stand-alone (its own guarded camera) and
# as flypath includes it (flypath_frame declared, a camera after the include).
# Fails on a povray error, a missing or empty PNG, or any POV-Ray warning
# (e.g. "More than one camera"). Exit 77 (ctest skip) without povray.
# Usage: scenes_render.sh SCENE.pov OUTDIR
set -u
scene=$1
out=$2
if ! command -v povray >/dev/null 2>&1; then
    echo "SKIP: povray not found (install it with: apt-get install povray)"
    exit 77
fi
name=$(basename "$scene" .pov)
mkdir -p "$out" || exit 1
frame="$out/$name-frame.pov"
cat >"$frame" <<POV
#version 3.7;
#declare flypath_frame = 7;
#declare flypath_time = 0.25;
#include "$scene"
camera { perspective right x*64/48 up y angle 60 location <1, 2, -5> look_at <0, 1, 0> }
POV
status=0
for input in "$scene" "$frame"; do
    png="$out/$(basename "$input" .pov).png"
    rm -f "$png"
    povray -D +W64 +H48 -A +FN +K0.25 +O"$png" "$input" >"$png.log" 2>&1
    rc=$?
    if [ "$rc" -ne 0 ]; then
        echo "FAIL: povray exited $rc on $input (log $png.log):"
        grep -i -A3 'error' "$png.log" | head -20
        status=1
    elif [ ! -s "$png" ]; then
        echo "FAIL: no image $png from $input"
        status=1
    elif grep -v 'Warning Stream' "$png.log" | grep -i 'warning' >/dev/null; then
        echo "FAIL: POV-Ray warned on $input (log $png.log):"
        grep -v 'Warning Stream' "$png.log" | grep -i -A2 'warning'
        status=1
    else
        echo "ok: $input -> $png"
    fi
done
exit $status
