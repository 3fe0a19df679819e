#!/usr/bin/env bash
# `flypath render` over a damaged or foreign manifest.json (ctest: cli_manifest_*).
# Usage: cli_manifest_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
# Exits 77 (ctest: skipped) when povray is not installed.
. "$(dirname "$0")/cli_test_lib.sh"
need_povray
cp "$data/tiny.yaml" "$data/tiny.pov" "$data/tiny_parts.inc" "$out/"
render() {  # LOG: renders tiny.yaml into $out/r
  "$flypath" render "$out/tiny.yaml" -o "$out/r" --no-assemble --progress lines >"$out/$1" 2>&1
}

case "$case_name" in
damaged-entry)
  # One bad entry used to discard the whole manifest: every frame rendered again.
  render 1.txt || fail "first render exited $? ($(cat "$out/1.txt"))"
  # The manifest is nlohmann-json's dump with an indent of 2: a frame's hash is
  # on the line after its key.
  sed -i '/^    "4": {$/{n;s/"hash": "[0-9a-f]*"/"hash": "not-a-hash"/}' "$out/r/manifest.json"
  grep -A1 '^    "4": {$' "$out/r/manifest.json" | contains '"hash": "not-a-hash"' \
    || fail "could not damage entry 4"
  render 2.txt || fail "second render exited $? ($(cat "$out/2.txt"))"
  grep -q "manifest.json: left out 1 damaged entry (frame 4: hash 'not-a-hash' is not 16 hex digits); its frame renders again" "$out/2.txt" \
    || fail "no warning naming the entry: $(cat "$out/2.txt")"
  [ "$(tail -n 1 "$out/2.txt")" = "rendered 1, skipped 9, failed 0" ] \
    || fail "last line: $(tail -n 1 "$out/2.txt")"
  grep -A1 '^    "4": {$' "$out/r/manifest.json" | contains '"hash": "[0-9a-f]\{16\}"' \
    || fail "entry 4 not rewritten"
  ;;
future-version)
  # A newer flypath's manifest was read as version 1 and overwritten.
  mkdir -p "$out/r"
  printf '{"flypath_manifest": 99, "frames": {}}\n' >"$out/r/manifest.json"
  cp "$out/r/manifest.json" "$out/before.json"
  render 1.txt
  rc=$?
  [ "$rc" = 2 ] || fail "exit $rc, expected 2 ($(cat "$out/1.txt"))"
  grep -q "is a render manifest of version 99; this flypath reads and writes version 1 only" "$out/1.txt" \
    || fail "no clear message: $(cat "$out/1.txt")"
  cmp -s "$out/before.json" "$out/r/manifest.json" || fail "the manifest was changed"
  ls "$out/r/frames/"*.png >/dev/null 2>&1 && fail "frames were rendered"
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"
