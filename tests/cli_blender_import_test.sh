#!/usr/bin/env bash
# `flypath import -q` with real Blender (issue 15's --quiet; ctest cli_blender_import_quiet):
# on success it prints nothing at all, stdout or stderr (errors only: docs/path-files.md, "Options
# every command takes"), and writes the same path file as without -q. The camera is
# tests/blender/make_cameras.py's bezier_cam, whose import warns, so that the run without
# -q shows what -q must suppress (the "wrote" line and the warnings). Exits 77 (skipped)
# without Blender.
# Usage: cli_blender_import_test.sh quiet FLYPATH DATA_DIR OUTPUT_DIR
. "$(dirname "$0")/cli_test_lib.sh"
need_blender
blender -b --factory-startup --python "$(dirname "$0")/blender/make_cameras.py" -- \
  "$out/cameras.blend" "$out" >"$out/make_cameras.log" 2>&1 \
  || fail "make_cameras.py failed: $(tail -5 "$out/make_cameras.log")"

"$flypath" import "$out/cameras.blend" --camera bezier_cam -o "$out/loud.yaml" \
  >"$out/loud.out" 2>"$out/loud.err" || fail "import exited $?: $(cat "$out/loud.out" "$out/loud.err")"
grep -q "^wrote $out/loud.yaml: camera 'bezier_cam', " "$out/loud.out" \
  || fail "import without -q printed no 'wrote' line: $(cat "$out/loud.out")"
grep -q "^flypath: warning: " "$out/loud.err" \
  || fail "import of bezier_cam without -q printed no warning: $(cat "$out/loud.err")"

"$flypath" import "$out/cameras.blend" --camera bezier_cam -o "$out/quiet.yaml" -q \
  >"$out/quiet.out" 2>"$out/quiet.err" || fail "import -q exited $?: $(cat "$out/quiet.out" "$out/quiet.err")"
[ -s "$out/quiet.out" ] && fail "import -q printed on stdout: $(cat "$out/quiet.out")"
[ -s "$out/quiet.err" ] && fail "import -q printed on stderr: $(cat "$out/quiet.err")"
cmp -s "$out/quiet.yaml" "$out/loud.yaml" \
  || fail "import -q wrote another file: $(diff "$out/loud.yaml" "$out/quiet.yaml" | head -5)"
# The file is a path flypath reads: 40 frames (Blender frames 1-40) and the CSV header.
lines=$("$flypath" sample "$out/quiet.yaml" -q | wc -l)
[ "$lines" -eq 41 ] || fail "sample of the quiet import printed $lines lines, expected 41"
echo "import -q printed nothing and wrote $(wc -l <"$out/quiet.yaml") lines, as without -q" \
  "($(wc -l <"$out/loud.err") lines of warnings there)"
