#!/usr/bin/env bash
# One shard of a limbmpc sweep per array task. Submit with scripts/slurm/submit.sh,
# or by hand:
#   sbatch --array=0-$((N-1)) scripts/slurm/sweep.sbatch CONFIG RUN_DIR [--set key=value ...]
# Task K runs the trials whose index % N == K into RUN_DIR/shard-K; a later
# `limbmpc report RUN_DIR/shard-*` merges them. Rerunning a task resumes it.
#SBATCH --job-name=limbmpc-sweep
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
config=$1; run=$2; shift 2
limbmpc=${LIMBMPC:-limbmpc}
shards=${SLURM_ARRAY_TASK_COUNT:?run this as an array job}
k=${SLURM_ARRAY_TASK_ID:?run this as an array job}
resume=()
[ -f "$run/shard-$k/config.yaml" ] && resume=(--resume)
exec "$limbmpc" run "$config" "$@" --shard "$k/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$run/shard-$k" "${resume[@]}"
