#!/bin/sh
# Times one 320x240 preview frame of each showcase scene (stand-alone camera)
# on one thread, as the README reports it. Usage: scenes/measure.sh [RUNS]
# Prints POV-Ray's own parse and trace CPU seconds, the process's user+sys
# CPU seconds and the wall time (from /usr/bin/time).
set -eu
runs=${1:-3}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d /tmp/flypath-measure.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
printf '%-12s %4s %10s %10s %10s %8s\n' scene run parse_cpu trace_cpu user+sys wall
for scene in gallery city; do
    i=1
    while [ "$i" -le "$runs" ]; do
        /usr/bin/time -f '%U %S %e' -o "$tmp/time" \
            povray -D +W320 +H240 +WT1 -A +FN +O"$tmp/$scene.png" "$here/$scene.pov" \
            >"$tmp/log" 2>&1
        parse=$(grep -A1 'Parse Time' "$tmp/log" | sed -n 's/.*with \([0-9.]*\) CPU-seconds.*/\1/p')
        trace=$(grep -A1 'Trace Time' "$tmp/log" | sed -n 's/.*with \([0-9.]*\) CPU-seconds.*/\1/p')
        set -- $(cat "$tmp/time")
        printf '%-12s %4d %10s %10s %10.2f %8s\n' "$scene" "$i" "$parse" "$trace" \
            "$(awk "BEGIN { print $1 + $2 }")" "$3"
        i=$((i + 1))
    done
done
