#!/bin/bash
# One shard of a lineseg evaluation per task of a SLURM job array (eval/README.md, "Sharded
# runs"). Submit N tasks, then merge their folders:
#   OUT=/scratch/eval sbatch --array=0-7 eval/cluster/slurm_eval.sbatch \
#       --random 100000 --seed 1001 --methods paper,issa
#   lineseg eval merge /scratch/eval/shard* --out /scratch/eval/merged
# Task i runs `lineseg eval ARGS --shard i/N --resume --out $OUT/shard<i>` with N the
# array's task count and --jobs the task's CPUs; --resume lets a requeued or preempted task
# keep what it recorded. LINESEG names the executable (default: lineseg on PATH).
#SBATCH --job-name=lineseg-eval
#SBATCH --cpus-per-task=2
#SBATCH --mem=1G
#SBATCH --time=02:00:00
#SBATCH --requeue
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?not a task of a job array (sbatch --array=0-N)}"
: "${SLURM_ARRAY_TASK_COUNT:?not a task of a job array (sbatch --array=0-N)}"
: "${OUT:?set OUT to the folder of the shards}"
exec "${LINESEG:-lineseg}" eval "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --resume \
  --out "$OUT/shard$SLURM_ARRAY_TASK_ID"
