#!/usr/bin/env bash
# Manifests at scale (issue 22): `flypath status` of an OUTDIR of N frames, and a
# 6-frame re-render into it, wall time, CPU time and peak memory, for each N.
#
# Usage: bench/manifest_scale.sh [BUILD_DIR] [N...]
#   BUILD_DIR defaults to build/release; N to 25000 100000 1000000. KEEP_OUTDIR=1 keeps
#   each OUTDIR (BUILD_DIR/bench/manifest_scale/oN) for profiling.
# The OUTDIR is synthetic: 6 frames rendered by tests/data/render/fake_povray.sh
# (a stand-in that copies one PNG) give it a real render record, then its
# manifest gets an entry per frame (hashes that status finds stale: it computes
# and compares every one either way; and the stamp a render records, size, mtime
# and inode, so that status trusts the file as render/frame_verifier.h says) and
# frames/ a hard link per frame to one 8x6 PNG; pov/ and logs/ get a file per frame
# too (hard links), as a rendered OUTDIR has them. `status --full` decodes every frame
# (what status cost before stamps, and what it costs once over a manifest of an
# older flypath). The re-render runs twice: the first writes the synthetic manifest
# whole once (it carries no journal id yet, as a manifest an older flypath wrote), the
# second appends its 6 entries to manifest.journal (render/manifest_journal_pvt.h), as
# every later re-render does. Needs GNU time (/usr/bin/time) and python3.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
shift || true
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(25000 100000 1000000)
flypath="$build/bin/flypath"
[[ -x $flypath ]] || { echo "build flypath first: $flypath" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "needs GNU time (apt-get install time)" >&2; exit 2; }
data=$PWD/tests/data/render
work="$PWD/$build/bench/manifest_scale"
rm -rf "$work"
mkdir -p "$work"
cp "$data/tiny.pov" "$data/tiny_parts.inc" "$work/"
export FAKE_POVRAY_IMAGE=$work/one.png FAKE_POVRAY_MARKER=$work/marker
cp "$data/flat_8x6.png" "$work/one.png"  # an 8x6 frame of one colour

measure() {  # LABEL COMMAND...: one line of figures
    local label=$1
    shift
    /usr/bin/time -f "%e %U %S %M" -o "$work/time.txt" "$@" >"$work/out.txt" 2>&1 || true
    read -r wall user sys rss < <(tail -n 1 "$work/time.txt")
    printf '%-34s wall %6.2f s  cpu %6.2f s  peak %5d MB  (%s)\n' "$label" "$wall" \
        "$(echo "$user + $sys" | bc)" "$((rss / 1024))" "$(tail -n 1 "$work/out.txt")"
}

for n in "${sizes[@]}"; do
    o=$work/o$n
    cat >"$work/path$n.yaml" <<YAML
fps: 24
size: [8, 6]
scene: tiny.pov
keys:
  - {frame: 0, position: [0, 1, -6], look_at: [0, 0, 0]}
  - {frame: $((n - 1)), position: [6, 2, 1], look_at: [0, 0, 0]}
YAML
    "$flypath" render "$work/path$n.yaml" -o "$o" --frames 0-5 --no-assemble -q \
        --povray "$data/fake_povray.sh" >/dev/null 2>&1
    python3 - "$o" "$n" <<'PY'
import json, os, shutil, sys
o, n = sys.argv[1], int(sys.argv[2])
m = json.load(open(os.path.join(o, "manifest.json")))
name = "frame_%%0%dd.png" % m["render"]["digits"]
first = os.path.join(o, "frames", name % 0)
# A scene and a log per frame, as a render leaves them (only their names matter here).
for folder, suffix in (("pov", ".pov"), ("logs", ".log")):
    one = os.path.join(o, folder, (name % 0)[:-4] + suffix)
    if not os.path.exists(one):
        open(one, "w").close()
    link = one
    for f in range(6, n):
        target = os.path.join(o, folder, (name % f)[:-4] + suffix)
        if (f - 6) % 60000 == 0 and f > 6:
            shutil.copyfile(one, target)
            link = target
        else:
            os.link(link, target)
base, stamp = first, None
for f in range(6, n):
    target = os.path.join(o, "frames", name % f)
    if (f - 6) % 60000 == 0 and f > 6:  # ext4 allows 65,000 links to one file
        shutil.copyfile(first, target)
        base, stamp = target, None
    else:
        os.link(base, target)
    if stamp is None:  # the links of one file share its stamp
        st = os.stat(target)
        stamp = "%d %d.%09d %d" % (st.st_size, st.st_mtime_ns // 10**9,
                                   st.st_mtime_ns % 10**9, st.st_ino)
    # As flypath records a frame it accepted: its file's stamp (core/file_stamp.h).
    m["frames"][str(f)] = {"hash": "%016x" % f, "cpu_seconds": 0.05, "stat": stamp}
m["render"]["selection"] = "0-%d" % (n - 1)
with open(os.path.join(o, "manifest.json"), "w") as out:
    json.dump(m, out, indent=2)
    out.write("\n")
PY
    echo "$n frames ($(du -m "$o/manifest.json" | cut -f1) MB manifest):"
    measure "  status" "$flypath" status "$o" --povray "$data/fake_povray.sh"
    measure "  status --full (decodes every frame)" "$flypath" status "$o" --full \
        --povray "$data/fake_povray.sh"
    digits=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["render"]["digits"])' "$o/manifest.json")
    for run in "first: writes the manifest whole" "later: 6 journal lines"; do
        for f in 0 1 2 3 4 5; do rm -f "$(printf "%s/frames/frame_%0${digits}d.png" "$o" "$f")"; done
        measure "  render --frames 0-5 ($run)" "$flypath" render "$work/path$n.yaml" -o "$o" \
            --frames 0-5 --no-assemble --povray "$data/fake_povray.sh"
    done
    [ -n "${KEEP_OUTDIR:-}" ] || rm -rf "$o"
done
