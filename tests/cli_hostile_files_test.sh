#!/usr/bin/env bash
# What flypath reads that others may have put there (issue 22, docs/rendering.md,
# "Reliability"): a FIFO or /dev/zero in place of manifest.json, a manifest
# fragment, farm/render.yaml, Blender's identity cache, a scene or an #include,
# and a .blend that names a file of gigabytes. Each is refused or passed over
# with a message, never waited on or read until memory runs out: every command
# runs under `timeout` (a hang is exit 124) and, outside ASan, a 3 GB limit on
# its address space (a read of /dev/zero dies of bad_alloc, exit 70).
# Usage: cli_hostile_files_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
. "$(dirname "$0")/cli_test_lib.sh"

# run NAME ARGS...: flypath ARGS under the limits, output in $out/NAME.txt, exit
# code in $rc.
# ASan reserves terabytes of shadow memory up front: no address-space limit there.
ldd "$flypath" 2>/dev/null | contains libasan && sanitized=1 || sanitized=0
run() {
  local name=$1
  shift
  (
    [ $sanitized -eq 1 ] || ulimit -v 3000000
    exec timeout -k 5 60 "$flypath" "$@"
  ) >"$out/$name.txt" 2>&1 </dev/null
  rc=$?
  [ $rc -eq 124 ] || [ $rc -eq 137 ] && fail "$name: flypath $* hung ($(cat "$out/$name.txt"))"
  [ $rc -eq 70 ] && fail "$name: flypath $* failed as a bug ($(cat "$out/$name.txt"))"
  return 0
}
expect_rc() {  # NAME CODE
  [ "$rc" -eq "$2" ] || fail "$1 exited $rc, expected $2 ($(cat "$out/$1.txt"))"
}
expect_text() {  # NAME TEXT
  grep -qF -- "$2" "$out/$1.txt" || fail "$1 does not say '$2': $(cat "$out/$1.txt")"
}
# special KIND FILE: FILE becomes a FIFO (fifo) or a link to /dev/zero (zero).
special() {
  rm -rf "$2"
  if [ "$1" = fifo ]; then mkfifo "$2"; else ln -s /dev/zero "$2"; fi
}
what_of() {  # KIND: how flypath names it
  if [ "$1" = fifo ]; then echo "is not a regular file (a pipe)"; else echo "is not a regular file (a character device)"; fi
}

cp "$data/tiny.yaml" "$data/tiny.pov" "$data/tiny_parts.inc" "$out/"
o=$out/o

case "$case_name" in
manifest-fifo | manifest-zero)
  # manifest.json: render starts it again (a damaged manifest only costs
  # re-renders) and replaces it with a file; status counts every frame as not
  # done; assemble goes on with its defaults.
  need_povray
  kind=${case_name#manifest-}
  mkdir -p "$o"
  special "$kind" "$o/manifest.json"
  run render render "$out/tiny.yaml" -o "$o" --frames 0-1 --no-assemble
  expect_rc render 0
  expect_text render "rendered 2, skipped 0, failed 0"
  [ -f "$o/manifest.json" ] && [ ! -L "$o/manifest.json" ] || fail "render left manifest.json $(ls -l "$o/manifest.json")"
  special "$kind" "$o/manifest.json"
  run status status "$o" --path "$out/tiny.yaml"
  expect_rc status 1
  expect_text status "manifest.json' $(what_of "$kind"); counting every frame as not done"
  run assemble assemble "$o" --no-mp4 --no-sheet
  expect_text assemble "$(what_of "$kind")"
  ;;
fragment-fifo | fragment-zero)
  # A lock-free run's fragment in manifest.d: skipped and named.
  need_povray
  kind=${case_name#fragment-}
  run render render "$out/tiny.yaml" -o "$o" --frames 0-1 --no-assemble
  expect_rc render 0
  mkdir -p "$o/manifest.d"
  special "$kind" "$o/manifest.d/other-1.json"
  run status status "$o"
  expect_rc status 0
  expect_text status "2 of 2 frames done"
  run render2 render "$out/tiny.yaml" -o "$o" --frames 0-1 --no-assemble
  expect_rc render2 0
  expect_text render2 "rendered 0, skipped 2, failed 0"
  ;;
farm-settings-fifo | farm-settings-zero)
  kind=${case_name#farm-settings-}
  run farm farm slurm "$out/tiny.yaml" -o "$o" --chunk-size 4
  expect_rc farm 0
  special "$kind" "$o/farm/render.yaml"
  run status status "$o"
  expect_rc status 5
  expect_text status "render.yaml' $(what_of "$kind")"
  ;;
scene-fifo | scene-zero | include-fifo | include-zero)
  # The scene, or a file it #includes: POV-Ray would wait on it or read it for
  # ever; flypath refuses it before anything renders.
  need_povray
  kind=${case_name#*-}
  file=$out/tiny.pov
  [ "${case_name%%-*}" = include ] && file=$out/tiny_parts.inc
  special "$kind" "$file"
  run render render "$out/tiny.yaml" -o "$o" --frames 0-1 --no-assemble
  [ $rc -ne 0 ] || fail "render of a scene with $file special exited 0"
  expect_text render "$(basename "$file")' $(what_of "$kind")"
  [ -e "$o/frames" ] && [ -n "$(ls "$o/frames")" ] && fail "render wrote frames: $(ls "$o/frames")"
  ;;
log-fifo | log-zero)
  # A chunk's log in OUTDIR/logs, the file its povray process writes (frames 0-1
  # on one process slot are one chunk): replaced by a file of the log, never
  # waited on or written through.
  need_povray
  kind=${case_name#log-}
  mkdir -p "$o/logs"
  special "$kind" "$o/logs/chunk_0000-0001.log"
  run render render "$out/tiny.yaml" -o "$o" --frames 0-1 --no-assemble -j 1
  expect_rc render 0
  expect_text render "rendered 2, skipped 0, failed 0"
  log=$o/logs/chunk_0000-0001.log
  [ -f "$log" ] && [ ! -L "$log" ] && grep -q "POV-Ray" "$log" ||
    fail "the chunk's log is not POV-Ray's: $(ls -l "$o/logs")"
  ;;
blend-fifo | blend-zero)
  need_blender
  kind=${case_name#blend-}
  sed 's/^scene: tiny.pov$/scene: shot.blend/' "$out/tiny.yaml" >"$out/blend.yaml"
  special "$kind" "$out/shot.blend"
  run render render "$out/blend.yaml" -o "$o" --frames 0-1 --no-assemble
  [ $rc -ne 0 ] || fail "render of a special .blend exited 0"
  expect_text render "shot.blend' $(what_of "$kind")"
  ;;
blend-large)
  # A .blend that names a file of 1 GiB (sparse: no disk): hashed in pieces, so
  # flypath's peak memory stays far below the file's size (read whole, it was
  # above it), then Blender refuses the stand-in .blend.
  need_blender
  [ -x /usr/bin/time ] || skip "needs GNU time (apt-get install time)"
  trap 'rm -f "$out/cache.bin"' EXIT
  truncate -s 1G "$out/cache.bin" || skip "cannot make a sparse file here"
  printf 'BLENDER-v304\0%s\0' "$out/cache.bin" >"$out/shot.blend"
  sed 's/^scene: tiny.pov$/scene: shot.blend/' "$out/tiny.yaml" >"$out/blend.yaml"
  /usr/bin/time -f "%M" -o "$out/peak.txt" timeout -k 5 300 "$flypath" render "$out/blend.yaml" \
    -o "$o" --frames 0 --no-assemble -j 1 >"$out/render.txt" 2>&1
  rc=$?
  [ $rc -eq 124 ] && fail "render hung ($(cat "$out/render.txt"))"
  grep -q "bad_alloc\|a bug in flypath" "$out/render.txt" && fail "render: $(cat "$out/render.txt")"
  peak=$(tail -n 1 "$out/peak.txt")
  [ "$peak" -lt 400000 ] || fail "render's peak memory was $peak KB for a .blend naming 1 GiB"
  echo "peak $peak KB"
  ;;
identity-cache-fifo | identity-cache-zero)
  # OUTDIR/blender/identity.txt, Blender's identity cache: worked out again and
  # replaced.
  need_blender
  kind=${case_name#identity-cache-}
  markers_blend "$out/markers.blend"
  cat >"$out/blend.yaml" <<'YAML'
fps: 24
size: [32, 24]
scene: markers.blend
keys:
  - {frame: 0, position: [0, 1, -6], look_at: [0, 0, 0]}
  - {frame: 1, position: [1, 1, -6], look_at: [0, 0, 0]}
YAML
  mkdir -p "$o/blender"
  special "$kind" "$o/blender/identity.txt"
  run render render "$out/blend.yaml" -o "$o" --no-assemble -j 1 --engine workbench
  expect_rc render 0
  [ -f "$o/blender/identity.txt" ] && [ ! -L "$o/blender/identity.txt" ] || fail "identity.txt: $(ls -l "$o/blender")"
  ;;
*)
  fail "unknown case '$case_name'"
  ;;
esac
echo "PASS: $case_name"
