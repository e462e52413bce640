#!/bin/sh
# bench-planners with the default planner set, repeated (issue 17: it segfaulted about half the
# time): how many of the repeats succeed, how many runs crashed, and how long they took.
#   bench/bench_planners_repeat.sh [REPEATS [RUNS [TIME]]]      (default 10, 2 and 0.2)
# Each repeat is `panelsim bench-planners worlds/tank.yaml --runs RUNS --time TIME` (15 planners
# × 5 problems × RUNS runs); a repeat succeeds when it exits 0. Crashed runs are counted from
# the runs.csv of each repeat (status `crashed`), so a contained crash is counted even though
# the command still succeeds. The load average is printed: on a shared machine compare runs
# made under the same load.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
panelsim=${PANELSIM:-$root/build/panelsim}
repeats=${1:-10} runs=${2:-2} time=${3:-0.2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
ok=0 crashed=0 total_runs=0
start=$(date +%s.%N)
i=1
while [ "$i" -le "$repeats" ]; do
  t0=$(date +%s.%N)
  status=0
  "$panelsim" bench-planners "$root/worlds/tank.yaml" --planners "$root/planners/default.yaml" --runs "$runs" --time "$time" \
    --out "$tmp/$i" > /dev/null 2> "$tmp/$i.stderr" || status=$?
  t1=$(date +%s.%N)
  if [ "$status" -eq 0 ]; then
    ok=$((ok + 1))
    n=$(tail -n +2 "$tmp/$i/runs.csv" | wc -l)
    c=$(awk -F, 'NR > 1 && $5 == "crashed"' "$tmp/$i/runs.csv" | wc -l)
    total_runs=$((total_runs + n)) crashed=$((crashed + c))
  else
    n=- c=-
  fi
  printf 'repeat %d: exit %d, %s runs, %s crashed, %.1f s\n' "$i" "$status" "$n" "$c" "$(awk "BEGIN { print $t1 - $t0 }")"
  i=$((i + 1))
done
end=$(date +%s.%N)
printf '%d of %d repeats succeeded; %d of %d runs crashed; %.1f s in all\n' "$ok" "$repeats" "$crashed" "$total_runs" "$(awk "BEGIN { print $end - $start }")"
