#!/usr/bin/env bash
# The SLURM job array script (eval/cluster/slurm_eval.sbatch) run as sbatch would run its
# tasks: once per SLURM_ARRAY_TASK_ID, then merged and compared with the one-machine result.
# A second run of a task resumes (a requeued task keeps its records).
#   slurm_array_test.sh LINESEG WORK
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
one_machine
for task in 0 1 2; do
  SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=1 \
    LINESEG="$LINESEG" OUT="$WORK/array" bash "$HERE/slurm_eval.sbatch" "${EVAL_ARGS[@]:1}"
done
# Task 1 requeued: nothing left to evaluate.
SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 LINESEG="$LINESEG" OUT="$WORK/array" \
  bash "$HERE/slurm_eval.sbatch" "${EVAL_ARGS[@]:1}" 2>"$WORK/requeue.err"
grep -q "records kept, 0 evaluated now" "$WORK/requeue.err" || fail "the requeued task evaluated again"
"$LINESEG" eval merge "$WORK"/array/shard* --out "$WORK/merged"
same "$WORK/one" "$WORK/merged"
echo "PASS"
