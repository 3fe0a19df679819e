#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`: clang, ASan + UBSan) and runs
# each for SECONDS (default 60). Fails on any crash, leak, UB report, or input
# that takes more than one second. CI runs it (.ci/run); fuzz/README.md says
# what to do with a failure. Usage: fuzz/run.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ is not installed (scripts/setup.sh installs it)" >&2
  exit 1
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

build=build/fuzz
mkdir -p "$build/artifacts"

# run TARGET DICT SEED_DIR...: the first corpus folder (in the build tree)
# collects what the fuzzer finds; the seeds are only read.
run() {
  local target=$1 dict=$2
  shift 2
  local corpus="$build/corpus/$target"
  mkdir -p "$corpus"
  local dict_arg=()
  [ -n "$dict" ] && dict_arg=(-dict="$dict")
  echo "== fuzz $target for ${seconds} s"
  # -timeout=1: an input that takes over a second is a failure (a hang).
  # error/timeout exit codes set to 1 so no failure looks like ctest's 77 skip.
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
    "$build/bin/${target}_fuzzer" "${dict_arg[@]}" \
      -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 \
      -error_exitcode=1 -timeout_exitcode=1 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/${target}-" \
      "$corpus" "$@" 2>"$build/${target}.log" || {
    tail -n 60 "$build/${target}.log" >&2
    echo "fuzz: $target failed; the input is in $build/artifacts/ (fuzz/README.md)" >&2
    return 1
  }
  grep -E '^(Done|stat::number_of_executed_units|stat::peak_rss_mb)' "$build/${target}.log" || true
}

run path_loader fuzz/path.dict fuzz/regressions/path_loader paths tests/data/path \
  tests/data/render tests/data/golden
run frame_spec "" fuzz/seeds/frame_spec
