#!/usr/bin/env bash
# Checks one embedded script as what it is (tests/scripts.cmake).
# Usage: script_check.sh python|sh|shellcheck FILE PYCACHE_DIR
# Exits 0 when it passes, 1 when not, 77 (skipped) when the tool is missing.
set -uo pipefail
mode=$1
file=$2
need() { command -v "$1" >/dev/null || { echo "SKIPPED: $1 is not installed"; exit 77; }; }
case $mode in
  python)
    need python3
    # The cache goes to the build tree, never beside the source.
    PYTHONPYCACHEPREFIX=$3 python3 -m py_compile "$file" ;;
  sh)
    sh -n "$file" ;;
  shellcheck)
    need shellcheck
    # Warnings and errors (style advice such as "expr is antiquated" is not: expr stands
    # where $((...)) would read a leading 0 as octal). A template's values are written by
    # flypath before the script runs (SC2154).
    shellcheck -s sh -S warning -e SC2154 "$file" ;;
  *)
    echo "script_check.sh: unknown mode '$mode'" >&2
    exit 2 ;;
esac
