#!/bin/sh
# Written by flypath farm slurm: after a failed task, renders only the chunks
# `flypath status` finds incomplete, then a new assemble job after them (an
# afterok dependency never fires once a task has failed, so the old assemble
# job is cancelled). Prints the job ids, as submit.sh does.
set -eu
# @values (commands/farm_command.cpp writes incomplete_chunks and array_limit here)
# OUTDIR: the sbatch files name their logs relative to it. $(...) drops the trailing
# newlines a folder's name may end with: an x keeps them.
here=$(dirname -- "$0"; printf x)
cd "${here%?x}/.."
# sbatch --parsable prints JOBID or JOBID;CLUSTER
jobid() { id=$(sbatch --parsable "$@") || exit 1; echo "${id%%;*}"; }
set +e
chunks=$(incomplete_chunks)
status=$?
set -e
[ "$status" -le 1 ] || { echo "resubmit: flypath status failed ($status)" >&2; exit "$status"; }
if [ -s farm/assemble.jobid ]; then scancel "$(cat farm/assemble.jobid)" || true; fi
if [ -n "$chunks" ]; then
  render=$(jobid --array="$chunks$array_limit" farm/render.sbatch)
  echo "$render" > farm/render.jobid
  echo "render job $render (chunks $chunks)"
  assemble=$(jobid --dependency=afterok:"$render" farm/assemble.sbatch)
else
  echo "every chunk is complete"
  assemble=$(jobid farm/assemble.sbatch)
fi
echo "$assemble" > farm/assemble.jobid
echo "assemble job $assemble"
