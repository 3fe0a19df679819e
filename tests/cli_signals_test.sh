#!/usr/bin/env bash
# SIGTERM and SIGINT end every command within seconds, whatever it is doing, with
# exit 143 or 130 and no temporaries left (issue 22; docs/rendering.md,
# "Reliability"). CASE is COMMAND-io (its output goes into a pipe that is full
# and never read: it blocks in write(), a system call SA_RESTART restarts) or
# COMMAND-busy (a path of 40,000 keys keeps it computing; signalled after 0.3 s of CPU). The signal alternates:
# SIGTERM for -io, SIGINT for -busy. COMMAND-forced is -busy with two SIGTERMs 0.2 s
# apart: the second ends the process in its signal handler (core/interrupt_cleanup.h),
# which must still leave nothing behind. clearance-probe is `check --clearance` stopped by
# SIGTERM while its (fake, hanging) povray probes run. import's and the clearance probes'
# private scratch folders go to $TMPDIR=OUTPUT_DIR/CASE/tmp, which must be empty at the end. Not a timed test: the
# bound (30 s) only tells an end from a hang; what the signal took is printed.
# Usage: cli_signals_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
. "$(dirname "$0")/cli_test_lib.sh"
command=${case_name%-*}
mode=${case_name##*-}
cp "$data/tiny.yaml" "$data/tiny.pov" "$data/tiny_parts.inc" "$out/"
export FAKE_POVRAY_IMAGE=$out/one.png FAKE_POVRAY_MARKER=$out/marker FAKE_POVRAY_MODE=hang
o=$out/o
path=$out/tiny.yaml
if [ "$mode" = busy ] || [ "$mode" = forced ]; then
  python3 "$data/../../../bench/make_long_path.py" 40000 "$out/long.yaml" || fail "make_long_path.py"
  sed -i 's/^fps: 24$/fps: 24\nscene: tiny.pov/' "$out/long.yaml"
  path=$out/long.yaml
fi
fake=$data/fake_povray.sh

case "$command" in
render) args=(render "$path" -o "$o" --no-assemble --povray "$fake" --progress lines) ;;
compare) args=(compare "$path" --modes slerp,squad -o "$o" --povray "$fake") ;;
status | assemble)
  "$flypath" render "$out/tiny.yaml" -o "$o" --no-assemble -q >/dev/null 2>&1 || need_povray
  [ -f "$o/manifest.json" ] || fail "the render to start from failed"
  if [ "$command" = status ]; then args=(status "$o" --path "$path"); else args=(assemble "$o"); fi
  ;;
check) args=(check "$path") ;;
clearance)
  # check --clearance while its probes run (fake povrays that hang): every one stopped,
  # the private probe folder (in $TMPDIR) removed.
  mkdir -p "$out/tmp"
  export TMPDIR=$out/tmp
  args=(check "$path" --clearance 0.3 --povray "$fake")
  ;;
sample) args=(sample "$path") ;;
emit) args=(emit "$path" -o "$o") ;;
export) args=(export "$path" --format gltf -o "$out/x.gltf") ;;
farm) args=(farm slurm "$path" -o "$o" --chunk-size 4 --povray "$fake") ;;
import)
  need_blender
  markers_blend "$out/markers.blend"
  mkdir -p "$out/tmp"
  export TMPDIR=$out/tmp
  args=(import "$out/markers.blend" -o "$out/imported.yaml")
  ;;
*) fail "unknown command '$command'" ;;
esac
[ "$command" = assemble ] && [ "$mode" != io ] && args+=(--fps 24)

if [ "$mode" = io ]; then
  signal=TERM
  mkfifo "$out/full"
  exec 3<>"$out/full"                    # a reader that never reads: open() does not wait
  head -c 65536 /dev/zero >"$out/full"   # the pipe's 64 KiB: the next write blocks
  "$flypath" "${args[@]}" >"$out/full" 2>&1 &
  pid=$!
  # Wait until it blocks writing its output (or, having none to write, until it ends).
  for _ in $(seq 600); do
    grep -q pipe_write "/proc/$pid/wchan" 2>/dev/null && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  grep -q pipe_write "/proc/$pid/wchan" 2>/dev/null \
    || fail "flypath ${args[*]} never blocked writing its output"
else
  if [ "$mode" = busy ]; then signal=INT; else signal=TERM; fi
  "$flypath" "${args[@]}" >"$out/log.txt" 2>&1 &
  pid=$!
  # Signal once it has computed for 0.3 s of CPU (utime + stime, in clock ticks);
  # import, whose work is Blender's, once Blender runs.
  for _ in $(seq 600); do
    if [ "$command" = import ] || [ "$mode" = probe ]; then
      pgrep -P "$pid" >/dev/null && break
      sleep 0.05
      continue
    fi
    ticks=$(awk '{print $14 + $15}' "/proc/$pid/stat" 2>/dev/null) || break
    [ "${ticks:-0}" -ge $(( $(getconf CLK_TCK) * 3 / 10 )) ] && break
    sleep 0.05
  done
  kill -0 "$pid" 2>/dev/null || fail "flypath ${args[*]} ended before the signal ($(tail -3 "$out/log.txt"))"
fi
sent=$(date +%s.%N)
kill -"$signal" "$pid"
if [ "$mode" = forced ]; then sleep 0.2; kill -"$signal" "$pid" 2>/dev/null; fi
for _ in $(seq 300); do
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
if kill -0 "$pid" 2>/dev/null; then
  kill -KILL "$pid"
  fail "flypath ${args[*]} still ran 30 s after SIG$signal"
fi
wait "$pid"
status=$?
took=$(echo "$(date +%s.%N) - $sent" | bc)
expected=$((128 + $(kill -l "$signal")))
[ "$status" -eq "$expected" ] || fail "flypath ${args[*]} exited $status after SIG$signal, expected $expected"
left=$(find "$out" -name '*.tmp-*')
[ -z "$left" ] || fail "temporaries left after SIG$signal: $left"
if [ "$command" = import ] || [ "$command" = clearance ]; then
  [ -z "$(ls -A "$out/tmp")" ] || fail "$command left its scratch folder: $(ls -AR "$out/tmp")"
fi
sleep 0.3
children=$(pgrep -f -- "$out/" | grep -vx "$$" || true)
[ -z "$children" ] || fail "processes left after SIG$signal: $(ps -o pid,cmd -p "${children//$'\n'/,}")"
echo "PASS: $case_name: exit $status ${took} s after SIG$signal"
