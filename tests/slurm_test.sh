#!/usr/bin/env bash
# `flypath farm slurm` on a real single-node Slurm cluster (ctest: farm_slurm),
# started by scripts/slurm_cluster.sh and stopped at the end, whatever happens.
# A 40-frame path in chunks of 10, with a povray wrapper that fails frame 17 on
# every attempt: its task FAILS, the assemble job waits for ever
# (DependencyNeverSatisfied), `flypath status` names frame 17 and chunk 1;
# with the fault removed resubmit.sh renders chunk 1 alone and assembles, then
# status exits 0, a verify render does nothing, and the frames equal a local
# render's pixel for pixel.
# Usage: slurm_test.sh FLYPATH SOURCE_DIR OUTPUT_DIR
# Exits 77 (skipped) without Slurm, munge, povray or root.
set -uo pipefail
flypath=$1
source_dir=$2
out=$3/slurm
data=$source_dir/tests/data/render

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }
command -v povray >/dev/null || skip "povray is not installed"
for program in sbatch slurmctld slurmd munged; do
  command -v "$program" >/dev/null || skip "$program is not installed (scripts/setup.sh installs slurm-wlm and munge)"
done
command -v ffmpeg >/dev/null || skip "ffmpeg is not installed (the pixel comparison)"
[ "$(id -u)" -eq 0 ] || skip "slurmd needs root"

rm -rf "$out"
mkdir -p "$out/job" "$out/bin"
cluster=$out/cluster
cleanup() { "$source_dir/scripts/slurm_cluster.sh" stop "$cluster"; }
trap cleanup EXIT
trap 'exit 143' TERM INT  # a ctest timeout: still stop the daemons (EXIT trap)
FLYPATH_SLURM_PORT=${FLYPATH_SLURM_PORT:-16817} \
  "$source_dir/scripts/slurm_cluster.sh" start "$cluster" >"$out/cluster.txt" 2>&1
status=$?
[ $status -eq 77 ] && skip "$(cat "$out/cluster.txt")"
[ $status -eq 0 ] || fail "the cluster did not start: $(cat "$out/cluster.txt")"
export SLURM_CONF=$cluster/slurm.conf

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

start=$(date +%s)
o=$out/o
"$flypath" farm slurm "$out/job/forty.yaml" -o "$o" --chunk-size 10 --max-running 2 \
  --povray "$wrapper" --submit >"$out/submit.txt" 2>&1 || fail "farm slurm --submit exited $? ($(cat "$out/submit.txt"))"
render=$(job_of render "$out/submit.txt")
assemble=$(job_of assemble "$out/submit.txt")
[ -n "$render" ] && [ -n "$assemble" ] || fail "no job ids in: $(cat "$out/submit.txt")"
wait_gone "$render"
scontrol -o show job "$render" >"$out/render-job.txt"  # one line per task
states=$(grep -o 'ArrayTaskId=[0-9]* \|JobState=[A-Z]*' "$out/render-job.txt" | paste -sd ' ')
# One record per task: chunk 1 (frames 10-19, with frame 17) FAILED, the others COMPLETED.
grep "ArrayTaskId=1 " "$out/render-job.txt" | grep -q "JobState=FAILED" \
  || fail "task 1 did not fail: $states"
[ "$(grep -c 'JobState=COMPLETED' "$out/render-job.txt")" -eq 3 ] || fail "tasks: $states"
wait_reason "$assemble" DependencyNeverSatisfied

"$flypath" status "$o" >"$out/status1.txt" 2>&1
status=$?
[ $status -eq 1 ] || fail "status exited $status on an incomplete OUTDIR ($(cat "$out/status1.txt"))"
grep -qx "missing: 17" "$out/status1.txt" || fail "status: $(cat "$out/status1.txt")"
grep -qx "chunk 1 (frames 10 to 19) incomplete: 17" "$out/status1.txt" \
  || fail "status: $(cat "$out/status1.txt")"
"$flypath" status "$o" --json >"$out/status1.json" 2>&1
grep -q '"chunk": 1, "first": 10, "last": 19, "missing_frames": \[17\]' "$out/status1.json" \
  || fail "status --json: $(cat "$out/status1.json")"
grep -q "injected fault" "$o"/farm/logs/render-"${render}"_1.log "$o/logs/frame_0017.log" \
  || fail "task 1's log does not show the fault"

rm "$fault"
"$o/farm/resubmit.sh" >"$out/resubmit.txt" 2>&1 || fail "resubmit.sh exited $? ($(cat "$out/resubmit.txt"))"
grep -q "(chunks 1)" "$out/resubmit.txt" || fail "resubmit.sh: $(cat "$out/resubmit.txt")"
render2=$(job_of render "$out/resubmit.txt")
assemble2=$(job_of assemble "$out/resubmit.txt")
[ -n "$render2" ] && [ -n "$assemble2" ] || fail "no job ids in: $(cat "$out/resubmit.txt")"
wait_gone "$assemble2"
scontrol show job "$assemble2" | grep -q "JobState=COMPLETED" \
  || fail "the new assemble job: $(scontrol show job "$assemble2" | grep JobState) ($(cat "$o"/farm/logs/assemble-"$assemble2".log))"
[ -z "$(squeue -h -j "$assemble" 2>/dev/null)" ] || fail "the old assemble job $assemble is still queued"
[ -s "$o/animation.gif" ] || fail "no animation.gif"

"$flypath" status "$o" >"$out/status2.txt" 2>&1 || fail "status exited $? ($(cat "$out/status2.txt"))"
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
