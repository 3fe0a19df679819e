#!/usr/bin/env bash
# End-to-end tests of flypath's reliability promises (ctest: cli_harden_*).
# Usage: cli_harden_test.sh CASE FLYPATH DATA_DIR OUTPUT_DIR
# Exits 77 (ctest: skipped) when a program or privilege the case needs is missing.
. "$(dirname "$0")/cli_test_lib.sh"
need() { command -v "$1" >/dev/null || skip "$1 is not installed"; }
cp "$data/tiny.yaml" "$data/tiny.pov" "$data/tiny_parts.inc" "$out/"

case "$case_name" in
threads-capped)
  # Under `taskset -c 0` flypath may use one CPU: --threads 4 is capped with
  # a note, and povray runs with +WT1 (the last wave's thread per core too).
  need taskset
  need povray
  export FAKE_POVRAY_MODE=ok FAKE_POVRAY_IMAGE="$out/fake.png" FAKE_POVRAY_MARKER="$out/marker"
  "$flypath" render "$out/tiny.yaml" -o "$out/seed" --frames 0 --no-assemble >/dev/null 2>&1 \
    || fail "seed render failed"
  cp "$out/seed/frames/frame_0000.png" "$out/fake.png"
  taskset -c 0 "$flypath" render "$out/tiny.yaml" -o "$out/t" --no-assemble --progress none \
    --threads 4 --povray "$data/fake_povray.sh" >"$out/1.txt" 2>"$out/err.txt" \
    || fail "render exited $? ($(cat "$out/err.txt"))"
  grep -q "note: --threads 4 is more than the 1 CPU flypath may use (limited by the CPU affinity mask); using 1" \
    "$out/err.txt" || fail "no note on the cap: $(cat "$out/err.txt")"
  for log in "$out"/t/logs/frame_*.log; do
    grep -q -- ' +WT1$' "$log" || fail "$(basename "$log"): $(head -n 1 "$log")"
  done
  [ "$(tail -n 1 "$out/1.txt")" = "rendered 10, skipped 0, failed 0" ] || fail "$(cat "$out/1.txt")"
  ;;
orphans)
  # kill -9 of flypath takes its povray processes with it (PR_SET_PDEATHSIG).
  # The fake povray execs `sleep 30`: the same process, so the signal reaches it.
  export FAKE_POVRAY_MODE=hang FAKE_POVRAY_IMAGE=/dev/null FAKE_POVRAY_MARKER="$out/marker"
  "$flypath" render "$out/tiny.yaml" -o "$out/k" --no-assemble --progress none -j 3 \
    --povray "$data/fake_povray.sh" >"$out/1.txt" 2>&1 &
  pid=$!
  children=""
  for _ in $(seq 1 500); do
    children=$(pgrep -P "$pid" | tr '\n' ' ')
    [ "$(echo $children | wc -w)" -ge 3 ] && break
    sleep 0.01
  done
  [ "$(echo $children | wc -w)" -ge 3 ] || { kill -9 "$pid"; fail "3 povray processes never started"; }
  kill -9 "$pid"
  wait "$pid" 2>/dev/null
  left=""
  for _ in $(seq 1 200); do
    left=""
    for child in $children; do kill -0 "$child" 2>/dev/null && left="$left $child"; done
    [ -z "$left" ] && break
    sleep 0.01
  done
  if [ -n "$left" ]; then
    kill -9 $left 2>/dev/null
    fail "povray processes outlived flypath:$left"
  fi
  ;;
full-disk)
  # OUTDIR on a small tmpfs that fills up: every message says why, nothing is
  # retried as if the scene were to blame, the summary line stays last, no
  # temporary is left, and the same command resumes once there is room.
  need povray
  mnt="$out/mnt"
  mkdir -p "$mnt"
  mount -t tmpfs -o size=1m flypath-test "$mnt" 2>/dev/null || skip "cannot mount a tmpfs (needs root)"
  trap 'umount "$mnt"' EXIT
  # The scenes first (emit writes the same ones render would), then fill
  # the disk but for 16 KiB: room for a log or two, not for the frames.
  "$flypath" emit "$out/tiny.yaml" -o "$mnt/o" >/dev/null 2>&1 || fail "emit into the tmpfs failed"
  avail=$(df -k --output=avail "$mnt" | tail -n 1)
  dd if=/dev/zero of="$mnt/filler" bs=1k count=$((avail - 16)) 2>/dev/null
  "$flypath" render "$out/tiny.yaml" -o "$mnt/o" --no-assemble --progress lines \
    >"$out/1.txt" 2>"$out/err.txt"
  status=$?
  [ "$status" -eq 3 ] || fail "exit $status, expected 3 ($(cat "$out/err.txt"))"
  tail -n 1 "$out/1.txt" | grep -Eq '^rendered [0-9]+, skipped 0, failed [1-9][0-9]*$' \
    || fail "last line: '$(tail -n 1 "$out/1.txt")'"
  grep -q "No space left on device" "$out/err.txt" || fail "no reason given: $(cat "$out/err.txt")"
  grep -q "rendering it once more" "$out/err.txt" && fail "a full disk was retried: $(cat "$out/err.txt")"
  grep -q "is out of space: no more frames were started" "$out/err.txt" \
    || fail "no word that the run stopped: $(cat "$out/err.txt")"
  left=$(find "$mnt/o" -name '*.tmp-*' -o -name '*.pov-state')
  [ -z "$left" ] || fail "temporaries left: $left"
  rm "$mnt/filler"
  "$flypath" render "$out/tiny.yaml" -o "$mnt/o" --no-assemble --progress lines \
    >"$out/2.txt" 2>"$out/err2.txt" || fail "resume exited $? ($(cat "$out/err2.txt"))"
  tail -n 1 "$out/2.txt" | grep -Eq '^rendered [0-9]+, skipped [0-9]+, failed 0$' \
    || fail "resume: '$(tail -n 1 "$out/2.txt")'"
  [ "$(ls "$mnt/o/frames" | grep -c '^frame_[0-9]*\.png$')" -eq 10 ] || fail "not 10 frames after resume"
  ;;
*) fail "unknown case $case_name" ;;
esac
echo "PASS: $case_name"
