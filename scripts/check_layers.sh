#!/usr/bin/env bash
# Checks that no stage of src/ includes a later stage's headers (CONTRIBUTING.md,
# "Layout"). The order of the data flow:
#   core < rotation < path < pov = blender < export < render < image = report
#     < commands = image_commands = image_module < cli
# (commands/ and image_commands/ are the subcommands in flypath_core and in
# flypath_images; image_module/ is the table and loader between them.)
# Prints every include that points up and exits 1, or prints
# "no include from a lower layer to a higher one" and exits 0.
# Usage: scripts/check_layers.sh [SRC_DIR]   (default: src beside this script)
set -euo pipefail
src=${1:-"$(dirname "$0")/../src"}

declare -A rank=([core]=0 [rotation]=1 [path]=2 [pov]=3 [blender]=3 [export]=4 [render]=5 [image]=6
                 [report]=6 [commands]=7 [image_commands]=7 [image_module]=7 [cli]=8)
violations=0
checked=0
while IFS= read -r file; do
  stage=${file#"$src"/}
  stage=${stage%%/*}
  [ -n "${rank[$stage]+x}" ] || { echo "check_layers: $file: unknown stage '$stage'" >&2; exit 2; }
  # Quoted includes of flypath headers: #include "STAGE/NAME.h"
  while IFS=: read -r line target; do
    target_stage=${target%%/*}
    [ -n "${rank[$target_stage]+x}" ] || continue
    checked=$((checked + 1))
    if [ "${rank[$target_stage]}" -gt "${rank[$stage]}" ]; then
      echo "${file#"$src"/}:$line: $stage includes $target (a later stage)"
      violations=$((violations + 1))
    fi
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$file" |
           sed -E 's/^([0-9]+):[^"]*"([^"]+)".*/\1:\2/')
done < <(find "$src" -name '*.h' -o -name '*.cpp' | sort)

if [ "$violations" -gt 0 ]; then
  echo "check_layers: $violations include(s) from a lower layer to a higher one" >&2
  exit 1
fi
echo "no include from a lower layer to a higher one ($checked includes of flypath headers checked)"
