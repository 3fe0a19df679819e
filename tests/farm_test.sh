#!/usr/bin/env bash
# End-to-end tests of what render farms rely on (ctest: farm_*): runs that
# share an OUTDIR across nodes or PID namespaces, hashes that do not depend on
# where things are installed, `flypath status`, `flypath farm slurm`'s files and
# `flypath emit --bundle`.
# Usage: farm_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
# Exits 77 (ctest: skipped) when a program the case needs is missing.
. "$(dirname "$0")/cli_test_lib.sh"
# json_field FILE EXPRESSION EXPECTED: python's str() of EXPRESSION over the
# JSON document `d` in FILE is EXPECTED.
json_field() {
  command -v python3 >/dev/null || skip "python3 is not installed (the JSON check)"
  local got
  got=$(python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); v = eval(sys.argv[2]); print(" ".join(map(str, v)) if isinstance(v, tuple) else v)' "$1" "$2") \
    || fail "$1 is not JSON: $(cat "$1")"
  [ "$got" = "$3" ] || fail "$2 in $1 is '$got', expected '$3'"
}

cp "$data/tiny.yaml" "$data/tiny.pov" "$data/tiny_parts.inc" "$out/"

case "$case_name" in
pid-namespaces)
  # Two runs on one OUTDIR, each in its own PID namespace (as two nodes, or
  # two containers, whose pids mean nothing to each other). Run A's povray
  # processes hold their temporaries open while run B starts, renders and
  # cleans up; neither may lose a frame.
  need_povray
  unshare -pf --mount-proc true 2>/dev/null || skip "unshare -pf --mount-proc is not permitted here"
  "$flypath" render "$out/tiny.yaml" -o "$out/seed" --frames 0 --no-assemble >/dev/null 2>&1 \
    || fail "seed render failed"
  export FAKE_POVRAY_IMAGE="$out/seed/frames/frame_0000.png" FAKE_POVRAY_MARKER="$out/marker"
  export FAKE_POVRAY_RELEASE="$out/release"
  # A's flypath gets a pid above B's: the processes before it in its
  # namespace take the low ones, so that its pid is free in B's namespace.
  FAKE_POVRAY_MODE=hold-open unshare -pf --mount-proc bash -c \
    '/bin/true; /bin/true; /bin/true; "$@"; exit $?' a "$flypath" render "$out/tiny.yaml" -o "$out/o" \
    --frames 0-4 --no-assemble --progress lines --povray "$data/fake_povray.sh" >"$out/a.txt" 2>&1 &
  a=$!
  for _ in $(seq 1 400); do
    [ "$(ls "$out/o/frames" 2>/dev/null | grep -c '\.tmp-')" -ge 5 ] && break
    sleep 0.05
  done
  [ "$(ls "$out/o/frames" | grep -c '\.tmp-')" -ge 5 ] || fail "run A never started its frames"
  unshare -pf --mount-proc "$flypath" render "$out/tiny.yaml" -o "$out/o" --frames 5-9 \
    --no-assemble --progress lines --povray "$data/fake_povray.sh" >"$out/b.txt" 2>&1 \
    || fail "run B exited $? ($(cat "$out/b.txt"))"
  expect_last "$out/b.txt" "rendered 5, skipped 0, failed 0"
  [ "$(ls "$out/o/frames" | grep -c '\.tmp-')" -ge 5 ] \
    || fail "run B removed run A's temporaries: $(ls "$out/o/frames" | tr '\n' ' ')"
  : > "$FAKE_POVRAY_RELEASE"
  wait "$a" || fail "run A exited $? ($(cat "$out/a.txt"))"
  expect_last "$out/a.txt" "rendered 5, skipped 0, failed 0"
  [ "$(ls "$out/o/frames" | grep -c '^frame_....\.png$')" -eq 10 ] \
    || fail "frames: $(ls "$out/o/frames" | tr '\n' ' ')"
  ls "$out/o/frames" | contains '\.tmp-' && fail "temporaries left: $(ls "$out/o/frames")"
  "$flypath" render "$out/tiny.yaml" -o "$out/o" --no-assemble --povray "$data/fake_povray.sh" \
    >"$out/c.txt" 2>&1 || fail "check run exited $?"
  expect_last "$out/c.txt" "rendered 0, skipped 10, failed 0"
  ;;
portable-hashes)
  # An OUTDIR rendered with the scene and path in one folder and povray at one
  # path is unchanged with the same files copied to another folder (another
  # mount point) and the same povray copied elsewhere with another mtime.
  need_povray
  mkdir -p "$out/node-a/job" "$out/bin"
  cp "$out/tiny.yaml" "$out/tiny.pov" "$out/tiny_parts.inc" "$out/node-a/job/"
  "$flypath" render "$out/node-a/job/tiny.yaml" -o "$out/node-a/out" --no-assemble \
    >"$out/1.txt" 2>&1 || fail "first render exited $? ($(cat "$out/1.txt"))"
  expect_last "$out/1.txt" "rendered 10, skipped 0, failed 0"
  cp -r "$out/node-a" "$out/node-b"
  cp "$(command -v povray)" "$out/bin/povray-copy"
  touch -d '2001-02-03 04:05:06' "$out/bin/povray-copy"
  "$flypath" render "$out/node-b/job/tiny.yaml" -o "$out/node-b/out" --no-assemble \
    --povray "$out/bin/povray-copy" >"$out/2.txt" 2>&1 || fail "second render exited $?"
  expect_last "$out/2.txt" "rendered 0, skipped 10, failed 0"
  # The hashes still cover the files' content: an edited include renders again.
  echo "// edited" >>"$out/node-b/job/tiny_parts.inc"
  "$flypath" render "$out/node-b/job/tiny.yaml" -o "$out/node-b/out" --no-assemble \
    --povray "$out/bin/povray-copy" >"$out/3.txt" 2>&1 || fail "third render exited $?"
  expect_last "$out/3.txt" "rendered 10, skipped 0, failed 0"
  ;;
blender-portable-hashes)
  # The same for Blender: an OUTDIR rendered over a .blend with Blender at one path is
  # unchanged with the files copied to another folder and the same Blender copied
  # elsewhere with another mtime (its identity is its version line and content, not
  # where it is); another Blender (other bytes) renders again.
  need_blender
  mkdir -p "$out/node-a/job" "$out/bin"
  markers_blend "$out/node-a/job/markers.blend"
  cat >"$out/node-a/job/path.yaml" <<YAML
fps: 2
size: [32, 24]
scene: markers.blend
keys:
  - {time: 0, position: [0, 1.2, -8], look_at: [0, 1, 0]}
  - {time: 1.5, position: [5, 2, -5], look_at: [0, 1, 0]}
YAML
  "$flypath" render "$out/node-a/job/path.yaml" -o "$out/node-a/out" --no-assemble -j 1 \
    >"$out/1.txt" 2>&1 || fail "first render exited $? ($(cat "$out/1.txt"))"
  expect_last "$out/1.txt" "rendered 4, skipped 0, failed 0"
  cp -r "$out/node-a" "$out/node-b"
  cp "$(command -v blender)" "$out/bin/blender-copy"
  touch -d '2001-02-03 04:05:06' "$out/bin/blender-copy"
  "$flypath" render "$out/node-b/job/path.yaml" -o "$out/node-b/out" --no-assemble -j 1 \
    --blender "$out/bin/blender-copy" >"$out/2.txt" 2>&1 || fail "second render exited $?"
  expect_last "$out/2.txt" "rendered 0, skipped 4, failed 0"
  # One byte more is another Blender: every frame renders again.
  printf '\0' >>"$out/bin/blender-copy"
  "$flypath" render "$out/node-b/job/path.yaml" -o "$out/node-b/out" --no-assemble -j 1 \
    --blender "$out/bin/blender-copy" >"$out/3.txt" 2>&1 || fail "third render exited $? ($(cat "$out/3.txt"))"
  expect_last "$out/3.txt" "rendered 4, skipped 0, failed 0"
  rm -f "$out/bin/blender-copy"  # 90 MB
  ;;
status)
  # `flypath status` of a farm OUTDIR: frames done, missing and stale, per
  # chunk; exit 0 only when complete.
  need_povray
  "$flypath" farm slurm "$out/tiny.yaml" -o "$out/o" --chunk-size 4 >"$out/farm.txt" 2>&1 \
    || fail "farm slurm exited $? ($(cat "$out/farm.txt"))"
  grep -q "10 frames in 3 chunks of 4" "$out/farm.txt" || fail "farm: $(cat "$out/farm.txt")"
  for f in render.yaml render.sbatch assemble.sbatch submit.sh resubmit.sh; do
    [ -f "$out/o/farm/$f" ] || fail "no farm/$f"
  done
  grep -q '^#SBATCH --array=0-2$' "$out/o/farm/render.sbatch" || fail "render.sbatch: no array 0-2"
  for k in 0 2; do
    "$flypath" render "$out/tiny.yaml" -o "$out/o" --chunk-size 4 --chunk-index $k >/dev/null 2>&1 \
      || fail "chunk $k exited $?"
  done
  "$flypath" status "$out/o" >"$out/1.txt" 2>&1
  [ $? -eq 1 ] || fail "status of an incomplete OUTDIR did not exit 1 ($(cat "$out/1.txt"))"
  grep -q "6 of 10 frames done, 4 missing, 0 stale" "$out/1.txt" || fail "status: $(cat "$out/1.txt")"
  grep -qx "chunk 1 (frames 4 to 7) incomplete: 4-7" "$out/1.txt" || fail "status: $(cat "$out/1.txt")"
  [ "$("$flypath" status "$out/o" --incomplete-chunks 2>/dev/null)" = 1 ] || fail "--incomplete-chunks is not 1"
  "$flypath" status "$out/o" --json >"$out/1.json" 2>"$out/1.err"
  [ $? -eq 1 ] || fail "status --json did not exit 1"
  json_field "$out/1.json" 'd["complete"], d["selected"], d["done"], d["missing_frames"], d["chunk_size"], d["chunks"]' \
    'False 10 6 [4, 5, 6, 7] 4 3'
  json_field "$out/1.json" 'd["incomplete_chunks"]' \
    "[{'chunk': 1, 'first': 4, 'last': 7, 'missing_frames': [4, 5, 6, 7], 'stale_frames': []}]"
  # An edited include makes the rendered frames stale.
  echo "// edited" >>"$out/tiny_parts.inc"
  "$flypath" status "$out/o" --json >"$out/2.json" 2>&1
  [ $? -eq 1 ] || fail "status --json did not exit 1"
  json_field "$out/2.json" 'd["stale_frames"]' '[0, 1, 2, 3, 8, 9]'
  [ "$("$flypath" status "$out/o" --incomplete-chunks 2>/dev/null)" = 0,1,2 ] || fail "not every chunk incomplete"
  "$flypath" render "$out/tiny.yaml" -o "$out/o" --no-assemble >/dev/null 2>&1 || fail "full render exited $?"
  "$flypath" status "$out/o" >"$out/3.txt" 2>&1 || fail "status of a complete OUTDIR exited $? ($(cat "$out/3.txt"))"
  grep -q "10 of 10 frames done, 0 missing, 0 stale" "$out/3.txt" || fail "status: $(cat "$out/3.txt")"
  grep -q "chunks of 4: 3 of 3 complete" "$out/3.txt" || fail "status: $(cat "$out/3.txt")"
  ;;
status-programs)
  # issue 22: farm/render.yaml sits in an OUTDIR others may write. The povray and
  # blender it names are a record: status runs its own (--povray, --blender, PATH)
  # and warns when they differ; resubmit.sh and assemble.sbatch pass theirs.
  need_povray
  "$flypath" farm slurm "$out/tiny.yaml" -o "$out/o" --chunk-size 4 >"$out/farm.txt" 2>&1 \
    || fail "farm slurm exited $? ($(cat "$out/farm.txt"))"
  grep -q " status $out/o --povray povray --incomplete-chunks; }$" "$out/o/farm/resubmit.sh" \
    || fail "resubmit.sh: $(grep status "$out/o/farm/resubmit.sh")"
  grep -q "^.* status $out/o --povray povray || " "$out/o/farm/assemble.sbatch" \
    || fail "assemble.sbatch: $(grep status "$out/o/farm/assemble.sbatch")"
  "$flypath" render "$out/tiny.yaml" -o "$out/o" --no-assemble >/dev/null 2>&1 || fail "render exited $?"
  mkdir -p "$out/bin"
  for program in povray blender; do
    printf '#!/bin/sh\ntouch "%s/ran-%s"\nexec %s "$@"\n' "$out" "$program" "$program" >"$out/bin/evil-$program"
    chmod +x "$out/bin/evil-$program"
  done
  sed -i -e "s|^povray: .*|povray: \"$out/bin/evil-povray\"|" \
    -e "s|^blender: .*|blender: \"$out/bin/evil-blender\"|" "$out/o/farm/render.yaml"
  grep -q "evil-povray" "$out/o/farm/render.yaml" || fail "render.yaml: $(cat "$out/o/farm/render.yaml")"
  "$flypath" status "$out/o" >"$out/1.txt" 2>&1 || fail "status exited $? ($(cat "$out/1.txt"))"
  [ -e "$out/ran-povray" ] && fail "status ran the povray farm/render.yaml names"
  [ -e "$out/ran-blender" ] && fail "status ran the blender farm/render.yaml names"
  grep -qx "$out/o: 10 of 10 frames done, 0 missing, 0 stale" "$out/1.txt" || fail "status: $(cat "$out/1.txt")"
  grep -q "^flypath: warning: $out/o/farm/render.yaml says its tasks run '$out/bin/evil-povray'; status runs no program an OUTDIR names, and hashes with 'povray' (--povray)" \
    "$out/1.txt" || fail "no warning: $(cat "$out/1.txt")"
  "$flypath" status "$out/o" --povray "$out/bin/evil-povray" >"$out/2.txt" 2>&1
  [ -e "$out/ran-povray" ] || fail "status did not run the povray its command line names"
  grep -q "warning" "$out/2.txt" && fail "a warning when the programs agree: $(cat "$out/2.txt")"
  ;;
status-record)
  # `flypath status OUTDIR` of an OUTDIR plain `render` made: the manifest's
  # record says which path, orientation, size, quality, selection and naming;
  # were any of them not read, every frame would be missing or stale.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/plain" --frames 0-4 --size 24x18 --quality final \
    --orientation slerp --start-number 1 --no-assemble >"$out/0.txt" 2>&1 || fail "render exited $? ($(cat "$out/0.txt"))"
  "$flypath" status "$out/plain" >"$out/1.txt" 2>&1 || fail "status exited $? ($(cat "$out/1.txt"))"
  grep -qx "$out/plain: 5 of 5 frames done, 0 missing, 0 stale" "$out/1.txt" || fail "status: $(cat "$out/1.txt")"
  rm "$out/plain/frames/frame_0004.png"  # frame 3, at start number 1
  "$flypath" status "$out/plain" >"$out/2.txt" 2>&1
  [ $? -eq 1 ] || fail "status of an OUTDIR missing a frame did not exit 1 ($(cat "$out/2.txt"))"
  grep -qx "missing: 3" "$out/2.txt" || fail "status: $(cat "$out/2.txt")"
  # --path still overrides the record's path file: another path's poses are stale.
  sed 's/position: \[6, 2, 1\]/position: [6, 3, 1]/' "$out/tiny.yaml" >"$out/moved.yaml"
  cmp -s "$out/tiny.yaml" "$out/moved.yaml" && fail "moved.yaml is tiny.yaml: the sed matched nothing"
  "$flypath" status "$out/plain" --path "$out/moved.yaml" >"$out/3.txt" 2>&1
  [ $? -eq 1 ] || fail "status --path of another path did not exit 1"
  grep -q "stale (the path would render them differently now): " "$out/3.txt" || fail "status --path: $(cat "$out/3.txt")"
  # A record whose path file is gone says how to go on.
  mkdir -p "$out/gone"
  cp "$out/tiny.yaml" "$out/tiny.pov" "$out/tiny_parts.inc" "$out/gone/"
  "$flypath" render "$out/gone/tiny.yaml" -o "$out/gone/o" --frames 0 --no-assemble >/dev/null 2>&1 || fail "render exited $?"
  rm "$out/gone/tiny.yaml"
  "$flypath" status "$out/gone/o" >"$out/4.txt" 2>&1
  [ $? -eq 2 ] || fail "status with the record's path file gone did not exit 2"
  grep -q "is not there (moved, or on another mount): give it with --path" "$out/4.txt" || fail "message: $(cat "$out/4.txt")"
  "$flypath" status "$out/gone/o" --path "$out/tiny.yaml" >"$out/5.txt" 2>&1 || fail "status --path exited $? ($(cat "$out/5.txt"))"
  grep -q "1 of 1 frames done" "$out/5.txt" || fail "status --path: $(cat "$out/5.txt")"
  ;;
status-json)
  # status --json through nlohmann-json: an OUTDIR whose name has a non-ASCII
  # letter and a byte that is not UTF-8 (written as U+FFFD) reads back.
  need_povray
  command -v python3 >/dev/null || skip "python3 is not installed (the JSON check)"
  name=$(printf 'r\303\251sum\303\251-\377-"q"\\')
  "$flypath" render "$out/tiny.yaml" -o "$out/$name" --frames 0-1 --no-assemble --no-report \
    >"$out/0.txt" 2>&1 || fail "render exited $? ($(cat "$out/0.txt"))"
  "$flypath" status "$out/$name" --json >"$out/1.json" 2>"$out/1.err" || fail "status exited $? ($(cat "$out/1.err"))"
  OUTDIR="$out/$name" python3 - "$out/1.json" <<'PY' || fail "status --json: $(cat "$out/1.json")"
import json, os, sys
d = json.load(open(sys.argv[1], encoding="utf-8"))
want = os.environb[b"OUTDIR"].decode("utf-8", errors="replace")
assert d["outdir"] == want, (d["outdir"], want)
assert "\ufffd" in d["outdir"] and "\u00e9" in d["outdir"]
assert list(d) == ["outdir", "complete", "selected", "done", "missing_frames", "stale_frames"], list(d)
assert (d["complete"], d["selected"], d["done"], d["missing_frames"], d["stale_frames"]) == (True, 2, 2, [], []), d
PY
  ;;
status-verbosity)
  # status --quiet prints the status alone (no warnings); --verbose also says
  # what it checks against.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/o" --frames 0-1 --no-assemble >/dev/null 2>&1 || fail "render exited $?"
  "$flypath" status "$out/o" -v >"$out/1.txt" 2>"$out/1.err" || fail "status -v exited $?"
  grep -q "^flypath: status: 2 frames of .*tiny.yaml (from the render record in $out/o/manifest.json), rendered with povray over .*tiny.pov at 64x48$" "$out/1.err" \
    || fail "status -v: $(cat "$out/1.err")"
  grep -qx "$out/o: 2 of 2 frames done, 0 missing, 0 stale" "$out/1.txt" || fail "status -v: $(cat "$out/1.txt")"
  # A damaged manifest: a warning, which --quiet leaves out.
  printf '{"flypath_manifest": 1, "frames": {' >"$out/o/manifest.json"
  "$flypath" status "$out/o" --path "$out/tiny.yaml" >"$out/2.txt" 2>"$out/2.err"
  [ $? -eq 1 ] || fail "status with a damaged manifest did not exit 1"
  grep -q "flypath: warning: .*counting every frame as not done" "$out/2.err" || fail "no warning: $(cat "$out/2.err")"
  "$flypath" status "$out/o" --path "$out/tiny.yaml" -q >"$out/3.txt" 2>"$out/3.err"
  [ $? -eq 1 ] || fail "status -q with a damaged manifest did not exit 1"
  [ -s "$out/3.err" ] && fail "status -q printed on stderr: $(cat "$out/3.err")"
  grep -qx "$out/o: 0 of 10 frames done, 8 missing, 2 stale" "$out/3.txt" \
    || fail "status -q: $(cat "$out/3.txt")"
  ;;
blender)
  # A Blender path through the farm commands, without Slurm: render.sbatch
  # carries the Blender options, a chunk renders with them, status hashes with
  # Blender's identity (another Blender program makes every frame stale),
  # and emit --bundle refuses a .blend (exit 2, nothing written).
  command -v blender >/dev/null || skip "blender is not installed"
  source "$(dirname "$0")/farm_blender_path.sh"
  write_blender_path "$out" "$data/../../.."
  mkdir -p "$out/bin"
  wrapper=$out/bin/blender
  printf '#!/bin/sh\nexec blender "$@"\n' >"$wrapper"
  chmod +x "$wrapper"
  touch -d '2001-02-03 04:05:06' "$wrapper"
  "$flypath" farm slurm "$out/eight.yaml" -o "$out/o" --chunk-size 4 --blender "$wrapper" \
    --engine workbench >"$out/farm.txt" 2>&1 || fail "farm slurm exited $? ($(cat "$out/farm.txt"))"
  grep -q "8 frames in 2 chunks of 4" "$out/farm.txt" || fail "farm: $(cat "$out/farm.txt")"
  grep -q "^exec .* render .* --blender $wrapper --engine workbench --samples 16 -j \"\$((cpus \* 1))\"$" \
    "$out/o/farm/render.sbatch" || fail "render.sbatch: $(tail -n 1 "$out/o/farm/render.sbatch")"
  grep -q -- "--povray" "$out/o/farm/render.sbatch" && fail "render.sbatch passes --povray for a Blender path"
  "$flypath" render "$out/eight.yaml" -o "$out/o" --chunk-size 4 --chunk-index 1 --blender "$wrapper" \
    --engine workbench >"$out/1.txt" 2>&1 || fail "chunk 1 exited $? ($(cat "$out/1.txt"))"
  expect_last "$out/1.txt" "rendered 4, skipped 0, failed 0"
  "$flypath" status "$out/o" --blender "$wrapper" >"$out/2.txt" 2>&1
  [ $? -eq 1 ] || fail "status of a half-rendered OUTDIR did not exit 1 ($(cat "$out/2.txt"))"
  grep -qx "$out/o: 4 of 8 frames done, 4 missing, 0 stale" "$out/2.txt" || fail "status: $(cat "$out/2.txt")"
  grep -qx "chunk 0 (frames 0 to 3) incomplete: 0-3" "$out/2.txt" || fail "status: $(cat "$out/2.txt")"
  [ "$("$flypath" status "$out/o" --blender "$wrapper" --incomplete-chunks 2>/dev/null)" = 0 ] || fail "--incomplete-chunks is not 0"
  # Blender is known by its version line and its program's bytes: another
  # program (here the wrapper with one more line) makes every frame stale. Status
  # is given the program: it never runs the one farm/render.yaml names.
  printf '#!/bin/sh\n# another build\nexec blender "$@"\n' >"$wrapper"
  "$flypath" status "$out/o" --blender "$wrapper" >"$out/3.txt" 2>&1
  grep -qx "$out/o: 0 of 8 frames done, 4 missing, 4 stale" "$out/3.txt" || fail "status after Blender changed: $(cat "$out/3.txt")"
  printf '#!/bin/sh\nexec blender "$@"\n' >"$wrapper"
  "$flypath" status "$out/o" --blender "$wrapper" >"$out/4.txt" 2>&1
  grep -qx "$out/o: 4 of 8 frames done, 4 missing, 0 stale" "$out/4.txt" || fail "status: $(cat "$out/4.txt")"
  "$flypath" emit "$out/eight.yaml" -o "$out/bundle" --bundle >"$out/5.txt" 2>&1
  [ $? -eq 2 ] || fail "emit --bundle of a Blender path did not exit 2 ($(cat "$out/5.txt"))"
  grep -q "flypath: error: --bundle copies POV-Ray scenes; a Blender scene (.*markers.blend) cannot be bundled" "$out/5.txt" \
    || fail "emit --bundle: $(cat "$out/5.txt")"
  [ -e "$out/bundle" ] && fail "a refused emit --bundle wrote $(ls -R "$out/bundle")"
  ;;
bundle)
  # emit --bundle in a folder named with a space, a quote and $( ; moved to
  # another such folder with the original scene gone, its render.sh renders a
  # frame spec in parallel, skips finished frames, and needs only povray: the
  # wrapper hides POV-Ray's own include folder, so colors.inc comes from the
  # bundle. Frames equal flypath render's.
  need_povray
  command -v ffmpeg >/dev/null || skip "ffmpeg is not installed (the pixel comparison)"
  src="$out/my scenes/it's \$(here)"
  mkdir -p "$src"
  cp "$out/tiny.yaml" "$out/tiny.pov" "$out/tiny_parts.inc" "$src/"
  "$flypath" emit "$src/tiny.yaml" -o "$src/b" --bundle --frames 0-5 >"$out/1.txt" 2>&1 \
    || fail "emit --bundle exited $? ($(cat "$out/1.txt"))"
  grep -q "copied 3 scene files" "$out/1.txt" || fail "emit: $(cat "$out/1.txt")"
  # A second emit into the same folder leaves no scene of the first's frames.
  "$flypath" emit "$src/tiny.yaml" -o "$src/b" --bundle --frames 0-3 >"$out/2.txt" 2>&1 \
    || fail "second emit exited $?"
  grep -q "removed 2 scenes of frames no longer emitted" "$out/2.txt" || fail "emit: $(cat "$out/2.txt")"
  [ "$(ls "$src/b/pov")" = "$(printf 'frame_0000.pov\nframe_0001.pov\nframe_0002.pov\nframe_0003.pov')" ] \
    || fail "pov/ holds $(ls "$src/b/pov" | tr '\n' ' ')"
  "$flypath" render "$src/tiny.yaml" -o "$out/ref" --frames 0-3 --no-assemble >/dev/null 2>&1 \
    || fail "reference render exited $?"
  dest="$out/elsewhere/a 'b' \$(c)"
  mkdir -p "$out/elsewhere"
  mv "$src/b" "$dest"
  rm -rf "$out/my scenes"
  povray_only=$out/povray-without-includes
  mkdir -p "$out/empty"
  if unshare -m true 2>/dev/null; then
    cat >"$povray_only" <<WRAPPER
#!/bin/sh
exec unshare -m sh -c 'mount --bind "\$0" /usr/share/povray-3.7/include && exec povray "\$@"' '$out/empty' "\$@"
WRAPPER
  else
    echo "note: unshare -m is not permitted: POV-Ray's own include folder stays visible"
    printf '#!/bin/sh\nexec povray "$@"\n' >"$povray_only"
  fi
  chmod +x "$povray_only"
  (cd / && POVRAY=$povray_only "$dest/render.sh" -j 4 0-1) >"$out/3.txt" 2>&1 \
    || fail "render.sh 0-1 exited $? ($(cat "$out/3.txt"))"
  expect_last "$out/3.txt" "rendered 2, skipped 0, failed 0"
  (cd / && POVRAY=$povray_only "$dest/render.sh") >"$out/4.txt" 2>&1 || fail "render.sh exited $?"
  expect_last "$out/4.txt" "rendered 2, skipped 2, failed 0"
  ls "$dest/frames" | contains '\.tmp-' && fail "temporaries left: $(ls "$dest/frames")"
  pixels() { ffmpeg -loglevel error -i "$1/frames/frame_%04d.png" -f framemd5 - | grep -v '^#software'; }
  pixels "$out/ref" >"$out/ref.md5" && pixels "$dest" >"$out/bundle.md5" || fail "ffmpeg could not read the frames"
  diff "$out/ref.md5" "$out/bundle.md5" >/dev/null || fail "the bundle's frames differ from flypath render's"
  # Bad specs and failures.
  "$dest/render.sh" 2-9 >"$out/5.txt" 2>&1
  [ $? -eq 2 ] || fail "render.sh 2-9 (frames not emitted) did not exit 2"
  grep -q "frame 4 was not emitted" "$out/5.txt" || fail "render.sh: $(cat "$out/5.txt")"
  "$dest/render.sh" 1-x >/dev/null 2>&1
  [ $? -eq 2 ] || fail "render.sh 1-x did not exit 2"
  rm "$dest/frames/frame_0003.png"
  POVRAY=/bin/false "$dest/render.sh" >"$out/6.txt" 2>&1
  [ $? -eq 3 ] || fail "a failing povray did not make render.sh exit 3"
  expect_last "$out/6.txt" "rendered 0, skipped 3, failed 1"
  grep -q "frame_0003 failed (logs/frame_0003.log)" "$out/6.txt" || fail "render.sh: $(cat "$out/6.txt")"
  [ -e "$dest/frames/frame_0003.png" ] && fail "a failed frame was put in place"
  ls "$dest/frames" | contains '\.tmp-' && fail "a failed frame left its temporary"
  # Without --bundle, render.sh reaches the scene's folder, whatever its name.
  mkdir -p "$src"
  cp "$out/tiny.yaml" "$out/tiny.pov" "$out/tiny_parts.inc" "$src/"
  "$flypath" emit "$src/tiny.yaml" -o "$src/e" --frames 0-1 >/dev/null 2>&1 || fail "emit exited $?"
  "$src/e/render.sh" >"$out/7.txt" 2>&1 || fail "render.sh of a plain emit exited $? ($(cat "$out/7.txt"))"
  expect_last "$out/7.txt" "rendered 2, skipped 0, failed 0"
  ;;
lock-free)
  # --lock-free-manifest: two runs at once on one OUTDIR, each recording its
  # frames in its own fragment, no flock; status and a later run merge them.
  need_povray
  "$flypath" render "$out/tiny.yaml" -o "$out/o" --frames 0-4 --no-assemble --lock-free-manifest \
    >"$out/a.txt" 2>&1 &
  a=$!
  "$flypath" render "$out/tiny.yaml" -o "$out/o" --frames 5-9 --no-assemble --lock-free-manifest \
    >"$out/b.txt" 2>&1 || fail "run B exited $?"
  wait "$a" || fail "run A exited $?"
  [ -e "$out/o/manifest.json" ] && fail "a lock-free run wrote manifest.json"
  [ -e "$out/o/.lock" ] && fail "a lock-free run took the lock"
  [ "$(ls "$out/o/manifest.d" | grep -c '\.json$')" -eq 2 ] || fail "fragments: $(ls "$out/o/manifest.d")"
  "$flypath" status "$out/o" --path "$out/tiny.yaml" >"$out/s.txt" 2>&1 || fail "status: $(cat "$out/s.txt")"
  grep -q "10 of 10 frames done" "$out/s.txt" || fail "status: $(cat "$out/s.txt")"
  # Lock-free runs write no record: status needs the path file.
  "$flypath" status "$out/o" >"$out/s2.txt" 2>&1
  [ $? -eq 2 ] || fail "status of a lock-free OUTDIR without --path did not exit 2"
  grep -q "holds no record of what it renders .*: give the path file it renders with --path" "$out/s2.txt" \
    || fail "message: $(cat "$out/s2.txt")"
  "$flypath" render "$out/tiny.yaml" -o "$out/o" --no-assemble >"$out/c.txt" 2>&1 || fail "rerun exited $?"
  expect_last "$out/c.txt" "rendered 0, skipped 10, failed 0"
  ;;
*)
  fail "unknown case '$case_name'"
  ;;
esac
echo "PASS: $case_name"
