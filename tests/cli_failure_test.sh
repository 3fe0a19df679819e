#!/usr/bin/env bash
# A scene that fails every frame alike (issue 15): `flypath render` stops after
# the first frames, reports the error once and lists frames as ranges;
# `--keep-going` renders every frame and still prints the error once.
# Usage: cli_failure_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR. Exits 77 without povray.
. "$(dirname "$0")/cli_test_lib.sh"
need_povray
cp "$data/broken_long.yaml" "$data/broken.pov" "$out/"

case "$case_name" in
stops)
  "$flypath" render "$out/broken_long.yaml" -o "$out/r" --no-assemble --progress none \
    >"$out/out.txt" 2>"$out/err.txt"
  status=$?
  [ "$status" -eq 3 ] || fail "exit $status, expected 3"
  blocks=$(grep -c "Fatal error in parser: Cannot parse input" "$out/err.txt")
  [ "$blocks" -eq 1 ] || fail "the parse error is printed $blocks times: $(cat "$out/err.txt")"
  grep -q "stopped: the first 3 frames failed with the same error in the scene" "$out/err.txt" \
    || fail "no stop message: $(cat "$out/err.txt")"
  grep -q "the same error as frame" "$out/err.txt" || fail "repeats are not named"
  grep -q "not rendered: " "$out/err.txt" || fail "the frames not rendered are not listed"
  failed=$(tail -n 1 "$out/out.txt" | sed -n 's/^rendered 0, skipped 0, failed \([0-9]*\)$/\1/p')
  [ -n "$failed" ] || fail "last line: $(tail -n 1 "$out/out.txt")"
  [ "$failed" -ge 3 ] && [ "$failed" -lt 12 ] || fail "$failed frames failed, expected 3 to 11"
  ;;
keep-going)
  "$flypath" render "$out/broken_long.yaml" -o "$out/k" --no-assemble --progress none -j 4 \
    --keep-going >"$out/out.txt" 2>"$out/err.txt"
  status=$?
  [ "$status" -eq 3 ] || fail "exit $status, expected 3"
  [ "$(tail -n 1 "$out/out.txt")" = "rendered 0, skipped 0, failed 12" ] \
    || fail "last line: $(tail -n 1 "$out/out.txt")"
  blocks=$(grep -c "Fatal error in parser: Cannot parse input" "$out/err.txt")
  [ "$blocks" -eq 1 ] || fail "the parse error is printed $blocks times"
  grep -q "12 frames failed: 0-11 (rerun with --frames 0-11 after fixing)" "$out/err.txt" \
    || fail "no range list: $(cat "$out/err.txt")"
  grep -q "stopped:" "$out/err.txt" && fail "--keep-going stopped the run"
  ;;
*)
  fail "unknown case $case_name"
  ;;
esac
exit 0
