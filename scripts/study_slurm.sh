#!/bin/sh
# Runs a study on a Slurm cluster: one array task per shard, then a dependent job merges them.
#   scripts/study_slurm.sh STUDY.yaml SHARDS OUT_DIR [panelsim study options...]
# Each array task runs `panelsim study --shard K/SHARDS --resume` with all the cores Slurm gives
# it (--cpus-per-task, default 4), so a task that is preempted and requeued goes on where it
# stopped. The merge job writes OUT_DIR/merged with its summary. PANELSIM names the binary
# (default: build/panelsim beside this script); set SBATCH options (partition, time) as usual
# through SBATCH_* environment variables.
set -eu
[ $# -ge 3 ] || { echo "usage: $0 STUDY.yaml SHARDS OUT_DIR [panelsim study options]" >&2; exit 2; }
study=$1; shards=$2; out=$3; shift 3
panelsim=${PANELSIM:-$(cd "$(dirname "$0")/.." && pwd)/build/panelsim}
cpus=${CPUS_PER_TASK:-4}
mkdir -p "$out/logs"
array=$(sbatch --parsable --job-name=panelsim-study --array="1-$shards" --cpus-per-task="$cpus" --requeue \
  --output="$out/logs/shard-%a.log" \
  --wrap="\"$panelsim\" study \"$study\" --threads $cpus --shard \$SLURM_ARRAY_TASK_ID/$shards --out \"$out/shard-\$SLURM_ARRAY_TASK_ID\" --resume $*")
dirs=""
for k in $(seq 1 "$shards"); do dirs="$dirs \"$out/shard-$k\""; done
sbatch --job-name=panelsim-merge --dependency="afterok:$array" --output="$out/logs/merge.log" \
  --wrap="\"$panelsim\" merge $dirs --out \"$out/merged\""
echo "submitted array job $array ($shards shards) and its merge"
