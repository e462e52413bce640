#!/bin/sh
# Study throughput (issue 7): valve trials per second on one core in `corners` and `image` mode,
# and the speed-up of `panelsim study --threads 2` over `--threads 1` (target >= 1.8).
#   bench/study_bench.sh [CORNERS_TRIALS [IMAGE_TRIALS]]     (default 24 and 12)
# Trials per second are the runner's own (its last progress line: the trials alone, without the
# summary and plots written after them); CPU seconds per trial are the children's user + system
# time (GNU time), which a loaded machine does not inflate much; cores_used is that CPU time over
# the wall time: below the thread count, other work had the cores. The load average is printed
# before each run: on a shared machine compare runs made under the same load.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
panelsim=${PANELSIM:-$root/build/panelsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-8s %7s %6s %9s %10s %12s %11s %13s\n' mode threads trials wall_s trials/s cpu_s/trial cores_used load_before
for spec in "corners ${1:-24}" "image ${2:-12}"; do
  set -- $spec
  mode=$1 trials=$2
  printf 'world: %s/worlds/tank.yaml\ntasks: valve\ntrials: %s\nseed: 1\nfactors:\n  vision.mode: {fixed: %s}\n' \
    "$root" "$trials" "$mode" > "$tmp/$mode.yaml"
  for threads in 1 2; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f '%e %U %S' -o "$tmp/time" "$panelsim" study "$tmp/$mode.yaml" --threads "$threads" \
      --out "$tmp/$mode-$threads" > /dev/null 2> "$tmp/progress"
    rate=$(grep -o '[0-9.]* trials/s' "$tmp/progress" | tail -1 | cut -d' ' -f1)
    read -r wall user sys < "$tmp/time"
    cpu=$(echo "$user $sys $trials" | awk '{printf "%.3f", ($1 + $2) / $3}')
    cores=$(echo "$user $sys $wall" | awk '{printf "%.2f", ($1 + $2) / $3}')
    printf '%-8s %7s %6s %9s %10s %12s %11s %13s\n' "$mode" "$threads" "$trials" "$wall" "$rate" "$cpu" "$cores" "$load"
    eval "rate_${mode}_$threads=$rate"
  done
  eval "r1=\$rate_${mode}_1 r2=\$rate_${mode}_2"
  echo "$mode: --threads 2 over --threads 1: $(echo "$r2 $r1" | awk '{printf "%.2f", $1 / $2}')x"
done
