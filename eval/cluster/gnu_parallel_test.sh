#!/usr/bin/env bash
# The GNU parallel recipe of eval/README.md ("Sharded runs"), on this machine: 2 shards
# run through parallel, merged, compared with the one-machine result.
#   gnu_parallel_test.sh LINESEG WORK
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
command -v parallel >/dev/null || { echo "SKIP: GNU parallel is not installed (ci/install-deps)"; exit 77; }
one_machine
N=2
parallel --will-cite --halt now,fail=1 \
  "$LINESEG" "${EVAL_ARGS[@]}" --shard {}/$N --out "$WORK/shard{}" ::: $(seq 0 $((N - 1)))
"$LINESEG" eval merge "$WORK"/shard* --out "$WORK/merged"
same "$WORK/one" "$WORK/merged"
echo "PASS"
