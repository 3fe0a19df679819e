# Sourced by the CLI shell tests (cli_*_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR):
# sets case_name, flypath, data and a fresh, empty out=OUTPUT_DIR/CASE, and
# defines fail and need_povray (exit 77, ctest's skip code, without povray).
set -uo pipefail
case_name=$1
flypath=$2
data=$3
out=$4/$case_name

fail() { echo "FAIL: $*" >&2; exit 1; }
need_povray() { command -v povray >/dev/null || { echo "SKIPPED: povray is not installed"; exit 77; }; }
rm -rf "$out"
mkdir -p "$out"
