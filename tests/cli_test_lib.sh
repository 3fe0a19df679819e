# Sourced by the CLI shell tests (cli_*_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR):
# sets case_name, flypath, data and a fresh, empty out=OUTPUT_DIR/CASE, and
# defines fail, need_povray and need_blender (exit 77, ctest's skip code, without
# the program) and markers_blend FILE (scenes/markers.pov's balls as a .blend).
set -uo pipefail
case_name=$1
flypath=$2
data=$3
out=$4/$case_name

fail() { echo "FAIL: $*" >&2; exit 1; }
need_povray() { command -v povray >/dev/null || { echo "SKIPPED: povray is not installed"; exit 77; }; }
need_blender() { command -v blender >/dev/null || { echo "SKIPPED: blender is not installed"; exit 77; }; }
scenes=$(cd "$(dirname "${BASH_SOURCE[0]}")/../scenes" && pwd)
markers_blend() {
  blender -b --factory-startup --python "$scenes/markers_blend.py" -- "$scenes/markers.pov" "$1" \
    >"$1.log" 2>&1 || fail "markers_blend.py failed: $(tail -5 "$1.log")"
}
rm -rf "$out"
mkdir -p "$out"
