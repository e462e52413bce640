#!/bin/sh
# Runs a study's shards on one machine with GNU parallel (one process per shard, one thread each),
# then merges them:  scripts/study_parallel.sh STUDY.yaml SHARDS OUT_DIR [panelsim options...]
# e.g. scripts/study_parallel.sh results/currents/study.yaml 8 /tmp/currents --trials 2000
# Needs GNU parallel (apt-get install parallel). The merged rows equal a single run's.
set -eu
[ $# -ge 3 ] || { echo "usage: $0 STUDY.yaml SHARDS OUT_DIR [panelsim study options]" >&2; exit 2; }
study=$1; shards=$2; out=$3; shift 3
panelsim=${PANELSIM:-$(dirname "$0")/../build/panelsim}
seq 1 "$shards" | parallel --halt now,fail=1 --line-buffer \
  "$panelsim" study "$study" --threads 1 --shard "{}/$shards" --out "$out/shard-{}" --resume "$@"
dirs=""
for k in $(seq 1 "$shards"); do dirs="$dirs $out/shard-$k"; done
# shellcheck disable=SC2086
"$panelsim" merge $dirs --out "$out/merged"
