#!/usr/bin/env bash
# `flypath farm slurm` on a real single-node Slurm cluster (ctest: farm_slurm,
# farm_slurm_blender), started by scripts/slurm_cluster.sh and stopped at the
# end, whatever happens.
# povray: a 40-frame path in chunks of 10, with a povray wrapper that fails
# frame 17 on every attempt: its task FAILS, the assemble job waits for ever
# (DependencyNeverSatisfied), `flypath status` names frame 17 and chunk 1;
# with the fault removed resubmit.sh renders chunk 1 alone and assembles, then
# status exits 0, a verify render does nothing, and the frames equal a local
# render's pixel for pixel.
# blender: the same walk for an 8-frame .blend path in chunks of 4 (Workbench,
# 32x24), with a Blender wrapper that fails in array task 1 while the fault is
# there.
# Usage: slurm_test.sh CASE FLYPATH SOURCE_DIR OUTPUT_DIR
# Exits 77 (skipped) without Slurm, munge, the renderer or root.
set -uo pipefail
case_name=$1
flypath=$2
source_dir=$3
out=$4/slurm-$case_name
data=$source_dir/tests/data/render

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }
case "$case_name" in
povray)
  command -v povray >/dev/null || skip "povray is not installed"
  command -v ffmpeg >/dev/null || skip "ffmpeg is not installed (the pixel comparison)"
  port=16817 ;;
blender)
  command -v blender >/dev/null || skip "blender is not installed"
  port=16819 ;;
*) fail "unknown case '$case_name'" ;;
esac
command -v python3 >/dev/null || skip "python3 is not installed (the JSON check)"
for program in sbatch slurmctld slurmd munged; do
  command -v "$program" >/dev/null || skip "$program is not installed (scripts/setup.sh installs slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd needs root"

rm -rf "$out"
mkdir -p "$out/job" "$out/bin"
cluster=$out/cluster
cleanup() { "$source_dir/scripts/slurm_cluster.sh" stop "$cluster"; }
trap cleanup EXIT
trap 'exit 143' TERM INT  # a ctest timeout: still stop the daemons (EXIT trap)
FLYPATH_SLURM_PORT=${FLYPATH_SLURM_PORT:-$port} \
  "$source_dir/scripts/slurm_cluster.sh" start "$cluster" >"$out/cluster.txt" 2>&1
status=$?
[ $status -eq 77 ] && skip "$(cat "$out/cluster.txt")"
[ $status -eq 0 ] || fail "the cluster did not start: $(cat "$out/cluster.txt")"
export SLURM_CONF=$cluster/slurm.conf

# Waits until JOB has left the queue (every array task ended), up to 90 s.
wait_gone() {  # JOB
  for _ in $(seq 1 900); do
    [ -z "$(squeue -h -j "$1" -t PD,CF,R,CG,S 2>/dev/null)" ] && return 0
    sleep 0.1
  done
  fail "job $1 still queued after 90 s: $(squeue -j "$1")"
}
# Waits until JOB is pending with REASON, up to 30 s.
wait_reason() {  # JOB REASON
  for _ in $(seq 1 300); do
    [ "$(squeue -h -j "$1" -o %r 2>/dev/null)" = "$2" ] && return 0
    sleep 0.1
  done
  fail "job $1 is not pending with $2: $(squeue -j "$1" -o '%i %T %r')"
}
job_of() { sed -n "s/^$1 job \([0-9][0-9]*\).*/\1/p" "$2"; }
# After a submit that printed SUBMIT_OUTPUT: every render task ends, task TASK
# FAILED and COMPLETED others completed, and the assemble job waits for ever.
# Sets render and assemble (the job ids).
expect_one_failed_task() {  # SUBMIT_OUTPUT TASK COMPLETED
  render=$(job_of render "$1")
  assemble=$(job_of assemble "$1")
  [ -n "$render" ] && [ -n "$assemble" ] || fail "no job ids in: $(cat "$1")"
  wait_gone "$render"
  scontrol -o show job "$render" >"$out/render-job.txt"  # one line per task
  local states
  states=$(grep -o 'ArrayTaskId=[0-9]* \|JobState=[A-Z]*' "$out/render-job.txt" | paste -sd ' ')
  grep -q "JobState=FAILED" <<<"$(grep "ArrayTaskId=$2 " "$out/render-job.txt")" \
    || fail "task $2 did not fail: $states"
  [ "$(grep -c 'JobState=COMPLETED' "$out/render-job.txt")" -eq "$3" ] || fail "tasks: $states"
  wait_reason "$assemble" DependencyNeverSatisfied
}
# resubmit.sh of OUTDIR renders CHUNKS alone; then a new assemble job
# completes, the old one is gone, and there is an animation.
expect_resubmit() {  # OUTDIR CHUNKS
  "$1/farm/resubmit.sh" >"$out/resubmit.txt" 2>&1 || fail "resubmit.sh exited $? ($(cat "$out/resubmit.txt"))"
  grep -q "(chunks $2)" "$out/resubmit.txt" || fail "resubmit.sh: $(cat "$out/resubmit.txt")"
  local render2 assemble2
  render2=$(job_of render "$out/resubmit.txt")
  assemble2=$(job_of assemble "$out/resubmit.txt")
  [ -n "$render2" ] && [ -n "$assemble2" ] || fail "no job ids in: $(cat "$out/resubmit.txt")"
  wait_gone "$assemble2"
  grep -q "JobState=COMPLETED" <<<"$(scontrol show job "$assemble2")" \
    || fail "the new assemble job: $(scontrol show job "$assemble2" | grep JobState) ($(cat "$1"/farm/logs/assemble-"$assemble2".log))"
  [ -z "$(squeue -h -j "$assemble" 2>/dev/null)" ] || fail "the old assemble job $assemble is still queued"
  [ -s "$1/animation.gif" ] || fail "no animation.gif"
}

start=$(date +%s)
if [ "$case_name" = blender ]; then
  source "$source_dir/tests/farm_blender_path.sh"
  write_blender_path "$out/job" "$source_dir"
  fault=$out/fault
  : >"$fault"
  wrapper=$out/bin/blender
  cat >"$wrapper" <<WRAPPER
#!/bin/sh
# Blender, except in array task 1 while $fault exists.
if [ "\${SLURM_ARRAY_TASK_ID:-}" = 1 ] && [ -e '$fault' ]; then echo "injected fault" >&2; exit 1; fi
exec '$(command -v blender)' "\$@"
WRAPPER
  chmod +x "$wrapper"
  o=$out/o
  blend=(--blender "$wrapper" --engine workbench)
  "$flypath" farm slurm "$out/job/eight.yaml" -o "$o" --chunk-size 4 "${blend[@]}" --submit \
    >"$out/submit.txt" 2>&1 || fail "farm slurm --submit exited $? ($(cat "$out/submit.txt"))"
  expect_one_failed_task "$out/submit.txt" 1 1
  "$flypath" status "$o" --blender "$wrapper" >"$out/status1.txt" 2>&1
  status=$?
  [ $status -eq 1 ] || fail "status exited $status on an incomplete OUTDIR ($(cat "$out/status1.txt"))"
  grep -qx "$o: 4 of 8 frames done, 4 missing, 0 stale" "$out/status1.txt" \
    || fail "status: $(cat "$out/status1.txt")"
  grep -qx "chunk 1 (frames 4 to 7) incomplete: 4-7" "$out/status1.txt" \
    || fail "status: $(cat "$out/status1.txt")"
  grep -q "injected fault" "$o/logs/frame_0004.log" || fail "frame 4's log does not show the fault"
  rm "$fault"
  expect_resubmit "$o" 1
  "$flypath" status "$o" --blender "$wrapper" >"$out/status2.txt" 2>&1 || fail "status exited $? ($(cat "$out/status2.txt"))"
  grep -qx "$o: 8 of 8 frames done, 0 missing, 0 stale" "$out/status2.txt" \
    || fail "status: $(cat "$out/status2.txt")"
  "$flypath" render "$out/job/eight.yaml" -o "$o" --no-assemble "${blend[@]}" >"$out/verify.txt" 2>&1 \
    || fail "verify render exited $? ($(cat "$out/verify.txt"))"
  [ "$(tail -n 1 "$out/verify.txt")" = "rendered 0, skipped 8, failed 0" ] \
    || fail "verify render: $(tail -n 1 "$out/verify.txt")"
  [ "$(ls "$o/frames" | grep -c '^frame_....\.png$')" -eq 8 ] || fail "farm frames: $(ls "$o/frames" | tr '\n' ' ')"
  echo "PASS: a Blender path on Slurm, submit to verified in $(( $(date +%s) - start )) s"
  exit 0
fi

# 40 frames (0-39) of the tiny scene at 32x24.
cp "$data/tiny.pov" "$data/tiny_parts.inc" "$out/job/"
cat >"$out/job/forty.yaml" <<'YAML'
fps: 24
size: [32, 24]
scene: tiny.pov
keys:
  - {frame: 0, position: [0, 1, -6], look_at: [0, 0, 0]}
  - {frame: 20, position: [5, 2, -2], look_at: [0, 0, 0]}
  - {frame: 39, position: [6, 2, 1], look_at: [0, 0, 0]}
YAML
fault=$out/fault
: >"$fault"
wrapper=$out/bin/povray
cat >"$wrapper" <<WRAPPER
#!/bin/sh
# povray, except that frame 17 fails while $fault exists: alone, or in a
# chunk (POV-Ray's loop over a driver scene that includes each frame's scene).
hit=
for arg in "\$@"; do
  case "\$arg" in
    +Ipov/frame_0017.pov) hit=1 ;;
    +Ipov/chunk_*) grep -q 'pov/frame_0017.pov' "\${arg#+I}" && hit=1 ;;
  esac
done
if [ -n "\$hit" ] && [ -e '$fault' ]; then echo "injected fault" >&2; exit 1; fi
exec '$(command -v povray)' "\$@"
WRAPPER
chmod +x "$wrapper"

o=$out/o
"$flypath" farm slurm "$out/job/forty.yaml" -o "$o" --chunk-size 10 --max-running 2 \
  --povray "$wrapper" --submit >"$out/submit.txt" 2>&1 || fail "farm slurm --submit exited $? ($(cat "$out/submit.txt"))"
expect_one_failed_task "$out/submit.txt" 1 3

"$flypath" status "$o" --povray "$wrapper" >"$out/status1.txt" 2>&1
status=$?
[ $status -eq 1 ] || fail "status exited $status on an incomplete OUTDIR ($(cat "$out/status1.txt"))"
grep -qx "missing: 17" "$out/status1.txt" || fail "status: $(cat "$out/status1.txt")"
grep -qx "chunk 1 (frames 10 to 19) incomplete: 17" "$out/status1.txt" \
  || fail "status: $(cat "$out/status1.txt")"
"$flypath" status "$o" --povray "$wrapper" --json >"$out/status1.json" 2>&1
python3 - "$out/status1.json" <<'PY' || fail "status --json: $(cat "$out/status1.json")"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["incomplete_chunks"] == [{"chunk": 1, "first": 10, "last": 19, "missing_frames": [17], "stale_frames": []}], d
PY
grep -q "injected fault" "$o"/farm/logs/render-"${render}"_1.log "$o/logs/frame_0017.log" \
  || fail "task 1's log does not show the fault"

rm "$fault"
expect_resubmit "$o" 1

"$flypath" status "$o" --povray "$wrapper" >"$out/status2.txt" 2>&1 || fail "status exited $? ($(cat "$out/status2.txt"))"
grep -q "40 of 40 frames done, 0 missing, 0 stale" "$out/status2.txt" || fail "status: $(cat "$out/status2.txt")"
"$flypath" render "$out/job/forty.yaml" -o "$o" --no-assemble --povray "$wrapper" >"$out/verify.txt" 2>&1 \
  || fail "verify render exited $?"
[ "$(tail -n 1 "$out/verify.txt")" = "rendered 0, skipped 40, failed 0" ] \
  || fail "verify render: $(tail -n 1 "$out/verify.txt")"
elapsed=$(( $(date +%s) - start ))

"$flypath" render "$out/job/forty.yaml" -o "$out/local" --no-assemble >"$out/local.txt" 2>&1 \
  || fail "local render exited $?"
# Pixels, not bytes (povray's PNGs differ in their metadata): ffmpeg's MD5 of
# each decoded frame, in one process per folder.
pixels() { ffmpeg -loglevel error -i "$1/frames/frame_%04d.png" -f framemd5 - | grep -v '^#software'; }
pixels "$out/local" >"$out/local.md5" && pixels "$o" >"$out/farm.md5" || fail "ffmpeg could not read the frames"
[ "$(grep -vc '^#' "$out/local.md5")" -eq 40 ] || fail "the local render has not 40 frames"
diff "$out/local.md5" "$out/farm.md5" >/dev/null || fail "the farm's frames differ from a local render's: $(diff "$out/local.md5" "$out/farm.md5" | head -4)"
[ "$(ls "$o/frames" | grep -c '^frame_....\.png$')" -eq 40 ] || fail "farm frames: $(ls "$o/frames" | wc -l)"
echo "PASS: farm on Slurm, submit to verified in ${elapsed} s"
