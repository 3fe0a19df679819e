#!/usr/bin/env bash
# The scripts flypath writes, as it writes them, checked as what they are (ctest
# scripts.generated): emit's render.sh (POV-Ray and Blender), farm slurm's sbatch and submit
# scripts, camera.py and `export --format blender` compile (python3 -m py_compile) and parse
# (sh -n, bash -n; shellcheck at severity warning when installed). No renderer runs: nothing is rendered.
# Usage: generated_scripts_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
source "$(dirname "$0")/cli_test_lib.sh"
command -v python3 >/dev/null || skip "python3 is not installed"
cp "$data/tiny.yaml" "$data/tiny.pov" "$data/tiny_parts.inc" "$out/"
# A Blender path: emit and farm read the .blend's header and the files it names, nothing more.
printf 'BLENDER-v304' >"$out/scene.blend"
sed 's/^scene: .*/scene: scene.blend/' "$data/tiny.yaml" >"$out/blend.yaml"
grep -q '^scene: scene.blend' "$out/blend.yaml" || fail "tiny.yaml names no scene"
"$flypath" emit "$out/tiny.yaml" -o "$out/emit-pov" >"$out/1.txt" 2>&1 || fail "emit: $(cat "$out/1.txt")"
"$flypath" emit "$out/blend.yaml" -o "$out/emit-blend" >"$out/2.txt" 2>&1 \
  || fail "emit (Blender): $(cat "$out/2.txt")"
"$flypath" farm slurm "$out/tiny.yaml" -o "$out/farm-pov" --chunk-size 4 -q >"$out/3.txt" 2>&1 \
  || fail "farm: $(cat "$out/3.txt")"
"$flypath" farm slurm "$out/blend.yaml" -o "$out/farm-blend" --chunk-size 4 -q >"$out/4.txt" 2>&1 \
  || fail "farm (Blender): $(cat "$out/4.txt")"
"$flypath" export "$out/tiny.yaml" --format blender -o "$out/camera.py" >"$out/5.txt" 2>&1 \
  || fail "export: $(cat "$out/5.txt")"
checked=0
for f in "$out"/emit-pov/render.sh "$out"/emit-blend/render.sh "$out"/farm-*/farm/submit.sh \
         "$out"/farm-*/farm/resubmit.sh; do
  sh -n "$f" || fail "sh -n $f"
  if command -v shellcheck >/dev/null; then
    shellcheck -s sh -S warning "$f" || fail "shellcheck $f"
  fi
  checked=$((checked + 1))
done
for f in "$out"/farm-*/farm/*.sbatch; do
  bash -n "$f" || fail "bash -n $f"
  if command -v shellcheck >/dev/null; then
    shellcheck -s bash -S warning "$f" || fail "shellcheck $f"
  fi
  checked=$((checked + 1))
done
for f in "$out/camera.py" "$out/emit-blend/camera.py" "$out"/emit-blend/blender/*.py; do
  PYTHONPYCACHEPREFIX="$out/pycache" python3 -m py_compile "$f" || fail "py_compile $f"
  checked=$((checked + 1))
done
[ "$checked" -ge 11 ] || fail "checked only $checked scripts"
command -v shellcheck >/dev/null || echo "note: shellcheck is not installed; sh -n only"
echo "checked $checked generated scripts"
