#!/bin/sh
# Written by flypath farm slurm: submits the render array, then assemble.sbatch, which runs
# only once every render task has succeeded (afterok). Prints the job ids, also kept in
# farm/render.jobid and farm/assemble.jobid.
set -eu
# @values (commands/farm_command.cpp writes the array's chunks here, as a comment)
# OUTDIR: the sbatch files name their logs relative to it. $(...) drops the trailing
# newlines a folder's name may end with: an x keeps them.
here=$(dirname -- "$0"; printf x)
cd "${here%?x}/.."
# sbatch --parsable prints JOBID or JOBID;CLUSTER
jobid() { id=$(sbatch --parsable "$@") || exit 1; echo "${id%%;*}"; }
render=$(jobid farm/render.sbatch)
assemble=$(jobid --dependency=afterok:"$render" farm/assemble.sbatch)
echo "$render" > farm/render.jobid
echo "$assemble" > farm/assemble.jobid
echo "render job $render"
echo "assemble job $assemble"
