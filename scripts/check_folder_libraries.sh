#!/usr/bin/env bash
# Checks that each folder of src/ (a stage, with any folders inside it) adds
# its sources to exactly one target (CONTRIBUTING.md, "Layout"):
# flypath_core, flypath_images, or the flypath executable for cli/. Reads the
# `target_sources(TARGET ...)` calls in every CMakeLists.txt of the stage; a
# stage with .cpp files and none is an error too.
# Prints each stage with its target and exits 0, or names what is wrong and
# exits 1.
# Usage: scripts/check_folder_libraries.sh [SRC_DIR]   (default: src beside this script)
set -euo pipefail
src=${1:-"$(dirname "$0")/../src"}

wrong=0
for dir in "$src"/*/; do
  folder=$(basename "$dir")
  if [ -z "$(find "$dir" -name '*.cpp' -print -quit)" ]; then
    continue  # no sources of its own
  fi
  targets=$(find "$dir" -name CMakeLists.txt -exec sed -n -E \
              's/^[[:space:]]*target_sources[[:space:]]*\([[:space:]]*([A-Za-z0-9_:]+).*/\1/p' {} + |
            sort -u)
  count=$(printf '%s' "$targets" | grep -c . || true)
  if [ "$count" -ne 1 ]; then
    echo "check_folder_libraries: src/$folder/ adds sources to $count targets:" \
         "${targets//$'\n'/, } (expected exactly one)" >&2
    wrong=$((wrong + 1))
  else
    echo "src/$folder/: $targets"
  fi
done

if [ "$wrong" -gt 0 ]; then
  echo "check_folder_libraries: $wrong folder(s) not in exactly one library" >&2
  exit 1
fi
echo "each folder of src/ is in exactly one library"
