#!/usr/bin/env bash
# Peak memory of `flypath assemble` at 100 and 1000 synthetic frames: the
# frames are streamed (read one, hand it to the GIF, MP4 and sheet writers,
# drop it), so the peak must not grow with the number of frames.
#
# Usage: bench/assemble_memory.sh [BUILD_DIR] [WIDTHxHEIGHT]
#   BUILD_DIR defaults to build/release; the size to 320x240 (the default path size).
# Needs GNU time (/usr/bin/time) and oiiotool (openimageio-tools) for the frames.
# Prints one line per run: frames, wall seconds, "Maximum resident set size"
# of flypath itself and of the whole run including the ffmpeg child.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
size=${2:-320x240}
flypath="$build/bin/flypath"
[[ -x $flypath ]] || { echo "build flypath first: $flypath" >&2; exit 2; }
command -v oiiotool >/dev/null || { echo "needs oiiotool (apt-get install openimageio-tools)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "needs GNU time (apt-get install time)" >&2; exit 2; }

work="$build/bench/assemble_memory"
rm -rf "$work"
mkdir -p "$work/patterns"
w=${size%x*}
h=${size#*x}
# Ten distinct frames (a gradient and a moving disc, with noise so that the
# GIF and H.264 encoders do real work), copied round-robin into each sequence.
for i in $(seq 0 9); do
    oiiotool --pattern fill:topleft=0.1,0.2,0.6:topright=0.8,0.3,0.2:bottomleft=0.2,0.7,0.3:bottomright=0.9,0.9,0.1 "${size}" 3 \
        --pattern "noise:type=gaussian:mean=0:stddev=0.08:seed=$i" "${size}" 3 --add \
        --fill:color=1,1,1 "$((w / 8))x$((h / 4))+$((i * w / 12))+$((h / 3))" \
        -d uint8 -o "$work/patterns/p$i.png"
done

run() {
    local n=$1
    local dir="$work/n$n"
    mkdir -p "$dir/frames"
    for ((f = 0; f < n; f++)); do
        cp "$work/patterns/p$((f % 10)).png" "$(printf '%s/frames/frame_%04d.png' "$dir" "$f")"
    done
    # flypath alone (no MP4), then with the MP4 (ffmpeg is a child process:
    # GNU time reports the largest of flypath and its waited-for children).
    /usr/bin/time -v "$flypath" assemble "$dir" --fps 24 --no-mp4 >/dev/null 2>"$dir/time-nomp4.txt"
    /usr/bin/time -v "$flypath" assemble "$dir" --fps 24 >/dev/null 2>"$dir/time-all.txt"
    local rss_alone rss_all wall
    rss_alone=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$dir/time-nomp4.txt")
    rss_all=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$dir/time-all.txt")
    wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$dir/time-all.txt")
    printf '%5d frames %s: peak RSS %6d KiB (GIF + sheet), %6d KiB (GIF + sheet + MP4); wall %s\n' \
        "$n" "$size" "$rss_alone" "$rss_all" "$wall"
}

run 100
run 1000
