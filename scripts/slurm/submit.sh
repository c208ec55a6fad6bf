#!/usr/bin/env bash
# Submits a limbmpc sweep to Slurm as a job array of N shards plus a report
# job that runs when every shard has ended and merges them into RUN_DIR:
#   scripts/slurm/submit.sh N CONFIG RUN_DIR [--set key=value ...]
# Prints the report job's id. Set LIMBMPC to the binary's path if it is not on PATH;
# extra sbatch options go in SBATCH_OPTIONS (e.g. "--partition=cpu --time=02:00:00").
set -euo pipefail
shards=$1; config=$(realpath "$2"); run=$(realpath -m "$3"); shift 3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
limbmpc=${LIMBMPC:-$(command -v limbmpc || echo limbmpc)}
mkdir -p "$run"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array=0-$((shards - 1)) --output="$run/slurm-%A_%a.out" \
  --export=ALL,LIMBMPC="$limbmpc" "$here/sweep.sbatch" "$config" "$run" "$@")
# shellcheck disable=SC2086
report=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency=afterany:"$array" --output="$run/slurm-report-%j.out" \
  --job-name=limbmpc-report --wrap "'$limbmpc' report $(for k in $(seq 0 $((shards - 1))); do printf "'%s/shard-%d' " "$run" "$k"; done) --out '$run'")
echo "$report"
