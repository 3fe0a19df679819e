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
journal)
  # A manifest of 20,000 frames or more takes a re-render's few entries as lines of
  # manifest.journal (render/manifest_journal_pvt.h): manifest.json is not rewritten,
  # and render's planning and status read the journal. fake_povray.sh copies one PNG.
  n=20001
  export FAKE_POVRAY_IMAGE="$data/flat_8x6.png" FAKE_POVRAY_MARKER="$out/marker"
  cat >"$out/long.yaml" <<YAML
fps: 24
size: [8, 6]
scene: tiny.pov
keys:
  - {frame: 0, position: [0, 1, -6], look_at: [0, 0, 0]}
  - {frame: $((n - 1)), position: [6, 2, 1], look_at: [0, 0, 0]}
YAML
  long() {  # LOG: renders frames 0-2 of long.yaml into $out/j with the stand-in
    "$flypath" render "$out/long.yaml" -o "$out/j" --frames 0-2 --no-assemble \
      --povray "$data/fake_povray.sh" >"$out/$1" 2>&1
  }
  long 1.txt || fail "first render exited $? ($(cat "$out/1.txt"))"
  # The other 19,998 entries, as a long render leaves them (hashes that read stale).
  python3 - "$out/j/manifest.json" "$n" <<'PY' || fail "could not add entries"
import json, sys
m = json.load(open(sys.argv[1]))
for f in range(3, int(sys.argv[2])):
    m["frames"][str(f)] = {"hash": "%016x" % f, "cpu_seconds": 0.05}
json.dump(m, open(sys.argv[1], "w"), indent=2)
PY
  rm "$out/j/frames/frame_0000"[0-2].png
  long 2.txt || fail "second render exited $? ($(cat "$out/2.txt"))"
  grep -q '^  "journal": "[0-9a-f]\{16\}",$' "$out/j/manifest.json" \
    || fail "manifest.json written whole has no journal id: $(head -5 "$out/j/manifest.json")"
  [ ! -e "$out/j/manifest.journal" ] || fail "a journal beside a manifest just written whole"
  cp "$out/j/manifest.json" "$out/before.json"
  # A scene edit changes the three frames' hashes: their new entries are the journal's
  # only, so the renders and the status below are right only if they read it.
  echo "// edited" >>"$out/tiny.pov"
  long 3.txt || fail "third render exited $? ($(cat "$out/3.txt"))"
  [ "$(tail -n 1 "$out/3.txt")" = "rendered 3, skipped 0, failed 0" ] \
    || fail "third render: $(tail -n 1 "$out/3.txt")"
  cmp -s "$out/before.json" "$out/j/manifest.json" || fail "manifest.json was rewritten"
  id=$(sed -n 's/^  "journal": "\([0-9a-f]*\)",$/\1/p' "$out/j/manifest.json")
  [ "$(head -n 1 "$out/j/manifest.journal")" = "{\"flypath_manifest_journal\": 1, \"extends\": \"$id\"}" ] \
    || fail "journal header: $(head -n 1 "$out/j/manifest.journal")"
  [ "$(grep -c '^{"frame": [0-2], "hash": "[0-9a-f]\{16\}", "cpu_seconds": [0-9.]*, "stat": "' "$out/j/manifest.journal")" = 3 ] \
    || fail "journal entries: $(cat "$out/j/manifest.journal")"
  # Planning reads the journal: the three frames are unchanged now (manifest.json
  # alone holds their hashes from before the edit) ...
  long 4.txt || fail "fourth render exited $? ($(cat "$out/4.txt"))"
  [ "$(tail -n 1 "$out/4.txt")" = "rendered 0, skipped 3, failed 0" ] \
    || fail "fourth render: $(tail -n 1 "$out/4.txt")"
  # ... and so does status.
  "$flypath" status "$out/j" --povray "$data/fake_povray.sh" >"$out/status.txt" 2>&1
  grep -q "^$out/j: 3 of 3 frames done, 0 missing, 0 stale$" "$out/status.txt" \
    || fail "status: $(cat "$out/status.txt")"
  ;;
huge-pages)
  # render, status and compare restart once on a huge-page heap (core/huge_page_heap.h):
  # flypath itself runs with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES, and the
  # programs it runs see GLIBC_TUNABLES as flypath was given it.
  grep -q '\[madvise\]' /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null \
    || skip "transparent huge pages are not in madvise mode here (nothing to advise)"
  cat >"$out/envpov" <<'SH'
#!/bin/sh
# A povray that says what environment it and flypath (its parent) started with.
# (glibc rewrites GLIBC_TUNABLES in a process's own copy, so flypath's restart is
# read from the marker it set for the restarted process.)
parent() { tr '\0' '\n' </proc/$PPID/environ | sed -n "s/^$1=//p"; }
{ printf 'child: %s\n' "${GLIBC_TUNABLES-(unset)}"
  printf 'marker: %s\n' "${FLYPATH_HUGE_PAGE_RESTART-(unset)}"
  printf 'restarted with GLIBC_TUNABLES saved as: %s\n' "$(parent FLYPATH_HUGE_PAGE_RESTART)"
  printf 'flypath: %s\n' "$(parent GLIBC_TUNABLES)"
} >"$ENVPOV_LOG"
exit 1
SH
  chmod +x "$out/envpov"
  export ENVPOV_LOG="$out/env.txt"
  for given in "(unset)" "glibc.malloc.arena_max=4"; do
    rm -f "$ENVPOV_LOG"
    if [ "$given" = "(unset)" ]; then
      env -u GLIBC_TUNABLES "$flypath" render "$out/tiny.yaml" -o "$out/h" --frames 0 \
        --no-assemble --povray "$out/envpov" >"$out/h.txt" 2>&1
      expected=$(printf 'child: (unset)\nmarker: (unset)\nrestarted with GLIBC_TUNABLES saved as: -\nflypath: glibc.malloc.hugetlb=1')
    else
      GLIBC_TUNABLES=$given "$flypath" render "$out/tiny.yaml" -o "$out/h" --frames 0 \
        --no-assemble --povray "$out/envpov" >"$out/h.txt" 2>&1
      expected=$(printf 'child: %s\nmarker: (unset)\nrestarted with GLIBC_TUNABLES saved as: =%s' "$given" "$given")
    fi
    [ -f "$ENVPOV_LOG" ] || fail "the stand-in povray never ran: $(cat "$out/h.txt")"
    got=$(cat "$ENVPOV_LOG")
    [ "$given" = "(unset)" ] || got=$(head -n 3 "$ENVPOV_LOG")
    [ "$got" = "$expected" ] || fail "GLIBC_TUNABLES $given: $got (expected $expected)"
  done
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"
