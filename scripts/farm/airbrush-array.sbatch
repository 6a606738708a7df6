#!/usr/bin/env bash
# Renders a jobs file on a Slurm cluster as a job array: task k of an array of N runs shard k/N.
#
#   JOBS=/shared/looks/jobs.jsonl sbatch --array=0-15 scripts/farm/airbrush-array.sbatch
#
# Each task runs `airbrush batch JOBS --shard k/N --skip-existing`, so a task that was killed or preempted
# can simply be submitted again: the frames it finished are kept. Set AIRBRUSH to the airbrush binary when it
# is not on the PATH of the compute nodes. Any --array range works (1-16, 0-30:2): the shard index is the
# task's position in the array.
#SBATCH --job-name=airbrush
#SBATCH --cpus-per-task=2
#SBATCH --output=airbrush-%A_%a.log
set -euo pipefail

: "${JOBS:?set JOBS to the jobs file (JOBS.jsonl)}"
: "${SLURM_ARRAY_TASK_ID:?run this with sbatch --array=...}"
count="${SLURM_ARRAY_TASK_COUNT:?}"
min="${SLURM_ARRAY_TASK_MIN:-0}"
step="${SLURM_ARRAY_TASK_STEP:-1}"
shard=$(((SLURM_ARRAY_TASK_ID - min) / step))

exec "${AIRBRUSH:-airbrush}" batch "$JOBS" --shard "$shard/$count" --skip-existing ${AIRBRUSH_BATCH_ARGS:-}
