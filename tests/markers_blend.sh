#!/usr/bin/env bash
# scenes/markers.pov's balls as a .blend (scenes/markers_blend.py: one Blender run, about
# 3.5 s), built once per test run: ctest's fixture `markers_blend` (tests/blender.cmake)
# runs `markers_blend.sh --build SOURCE_DIR OUT`, which builds OUT when it is missing or
# older than the script or markers.pov (written under a temporary name, then renamed);
# the Catch2 tests find it there (blender_test_support.h's markersBlend()). A shell test
# that needs the scene runs `markers_blend.sh SOURCE_DIR DEST`, which copies the fixture's
# file ($FLYPATH_MARKERS_BLEND, set by ctest) to DEST, or builds DEST when run by hand.
# Exits 77 (skipped) without Blender.
set -uo pipefail
build() {  # SOURCE_DIR OUT
  local script=$1/scenes/markers_blend.py pov=$1/scenes/markers.pov out=$2
  if [ -f "$out" ] && [ "$out" -nt "$script" ] && [ "$out" -nt "$pov" ]; then
    return 0
  fi
  command -v blender >/dev/null || { echo "SKIPPED: blender is not installed"; exit 77; }
  mkdir -p "$(dirname "$out")" || exit 1
  local tmp="${out%.blend}.tmp-$$.blend"
  if ! blender -b --factory-startup --python "$script" -- "$pov" "$tmp" >"${out%.blend}_blend.log" 2>&1 ||
     [ ! -f "$tmp" ]; then
    echo "FAIL: markers_blend.py failed: $(tail -5 "${out%.blend}_blend.log")" >&2
    rm -f "$tmp"
    exit 1
  fi
  mv -f "$tmp" "$out"
}
if [ "${1:-}" = --build ]; then
  build "$2" "$3"
elif [ -n "${FLYPATH_MARKERS_BLEND:-}" ] && [ -f "$FLYPATH_MARKERS_BLEND" ]; then
  mkdir -p "$(dirname "$2")" && cp "$FLYPATH_MARKERS_BLEND" "$2"
else
  build "$1" "$2"
fi
