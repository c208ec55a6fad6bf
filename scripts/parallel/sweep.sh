#!/usr/bin/env bash
# A limbmpc sweep over several machines without a scheduler, with GNU Parallel:
#   scripts/parallel/sweep.sh N CONFIG RUN_DIR [hosts...]
# runs N shards (locally when no hosts are given; otherwise over ssh with
# `-S host1,host2`, which need limbmpc and this repo at the same path, and
# RUN_DIR on a shared filesystem), then merges them with limbmpc report.
# Rerun the same command after a failure: --joblog with --resume-failed
# reruns only the shards that failed or never ran, and each shard resumes
# its own finished trials.
set -euo pipefail
shards=$1; config=$(realpath "$2"); run=$(realpath -m "$3"); shift 3
limbmpc=${LIMBMPC:-$(command -v limbmpc || echo limbmpc)}
hosts=()
[ $# -gt 0 ] && hosts=(-S "$(IFS=,; echo "$*")")
mkdir -p "$run"
parallel --joblog "$run/joblog" --resume-failed "${hosts[@]}" --jobs 1 \
  "[ -f '$run/shard-{}/config.yaml' ] && r=--resume || r=; '$limbmpc' run '$config' --shard {}/$shards --out '$run/shard-{}' \$r" \
  ::: $(seq 0 $((shards - 1)))
"$limbmpc" report $(for k in $(seq 0 $((shards - 1))); do printf '%s/shard-%d ' "$run" "$k"; done) --out "$run"
