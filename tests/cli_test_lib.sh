# Sourced by the CLI shell tests (cli_*_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR):
# sets case_name, flypath, data and a fresh, empty out=OUTPUT_DIR/CASE, and
# defines fail, skip (exit 77, ctest's skip code), need_povray and need_blender
# (skip without the program), last_line FILE, expect_last FILE TEXT and
# markers_blend FILE (scenes/markers.pov's balls as a .blend), and contains
# GREP-ARGS (grep -q on stdin read to its end: under pipefail, grep -q's early
# exit can kill the writer with SIGPIPE and fail a pipeline that matched).
set -uo pipefail
case_name=$1
flypath=$2
data=$3
out=$4/$case_name

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }
need_povray() { command -v povray >/dev/null || skip "povray is not installed"; }
need_blender() { command -v blender >/dev/null || skip "blender is not installed"; }
last_line() { tail -n 1 "$1"; }
contains() { local text; text=$(cat); grep -q "$@" <<<"$text"; }
expect_last() {  # FILE TEXT
  [ "$(last_line "$1")" = "$2" ] || fail "last line of $1 is '$(last_line "$1")', expected '$2'"
}
scenes=$(cd "$(dirname "${BASH_SOURCE[0]}")/../scenes" && pwd)
markers_blend() {  # the fixture's copy (tests/markers_blend.sh)
  bash "$scenes/../tests/markers_blend.sh" "$scenes/.." "$1" || fail "no markers.blend for $1"
}
rm -rf "$out"
mkdir -p "$out"
