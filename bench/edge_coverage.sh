#!/bin/sh
# Does `panelsim edge` find a known threshold within its 95% interval? On tests/data/reach (the
# valve fails once the panel is too far for the arm's servo to reach the manipulation waypoint;
# nothing in that world is random), the threshold is first found by bisection of single trials
# (one trial at a distance tells its outcome), then `edge` runs REPS times with study seeds
# 1..REPS, and the script counts how often the interval holds the threshold.
#   bench/edge_coverage.sh [REPS] [TRIALS]     (defaults 40 and 24; THREADS, PANELSIM as usual)
#   FIRST=K bench/edge_coverage.sh REPS        seeds K..REPS only (to finish a run in parts)
# Not a timed test: it prints the coverage and the interval widths.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
panelsim=${PANELSIM:-$root/build/panelsim}
reps=${1:-40}
first=${FIRST:-1}
trials=${2:-24}
work=${WORK:-/tmp/panelsim_edge_coverage}
study=$root/tests/data/reach/study.yaml
world=$root/tests/data/reach/world.yaml
mkdir -p "$work"

succeeds() {  # one valve trial with the panel at $1 m
  "$panelsim" run "$world" --task valve --set panel.pose.xyz.0="$1" --out "$work/probe" >/dev/null 2>&1
}
lo=1.0 hi=1.3
succeeds $lo || { echo "$0: the valve fails at $lo m already" >&2; exit 1; }
! succeeds $hi || { echo "$0: the valve succeeds at $hi m still" >&2; exit 1; }
while [ "$(awk "BEGIN { print ($hi - $lo > 0.00002) }")" = 1 ]; do
  mid=$(awk "BEGIN { printf \"%.7f\", ($lo + $hi) / 2 }")
  if succeeds "$mid"; then lo=$mid; else hi=$mid; fi
done
threshold=$(awk "BEGIN { printf \"%.7f\", ($lo + $hi) / 2 }")
printf 'threshold by bisection: %.5f m (last success %.5f, first failure %.5f)\n' "$threshold" "$lo" "$hi"

for seed in $(seq "$first" "$reps"); do
  out=$work/seed-$seed
  rm -rf "$out"
  "$panelsim" edge "$study" --factor panel.pose.xyz.0 --success 0.9 --trials "$trials" --seed "$seed" --out "$out" \
    ${THREADS:+--threads "$THREADS"} >/dev/null 2>&1
  /usr/bin/python3 - "$out/edge.json" "$threshold" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["crossing"]
t = float(sys.argv[2])
low, high = c["ci95"]
inside = (low is None or low <= t) and (high is None or t <= high)
print("%s %.5f [%s, %s] width %s" % ("in " if inside else "OUT", c["estimate"], low, high, c["width"]))
PY
done 2>&1 | tee "$work/runs.txt"
covered=$(grep -c '^in ' "$work/runs.txt" || true)
echo "covered $covered of $((reps - first + 1)) (target: at least 95%)"
