#!/bin/sh
# ThreadSanitizer on planning (issue 17): builds the planning tests and panelsim with
# -DPANELSIM_SANITIZE=thread in a build folder of its own (default build-tsan, RelWithDebInfo),
# runs the planning tests, then one bench-planners run of the default planner set, and fails when
# ThreadSanitizer reports anything (or a run crashed). Not part of CI: the instrumented build of
# every layer takes a while on two cores (DEVELOPERS.md has the figures).
#   scripts/tsan_planning.sh [BUILD_DIR]
# OMPL, FCL and the other libraries are not instrumented: TSan sees panelsim's own code (the
# validity checker and motion validator that OMPL calls from PRM's threads, the progress sampler,
# the benchmark's processes) and the threads, locks and allocations of all, not the memory
# accesses made inside OMPL itself.
set -eu
cd "$(dirname "$0")/.."
dir=${1:-build-tsan}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPANELSIM_SANITIZE=thread -DPANELSIM_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$dir" -j2 --target test_planning panelsim
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Reports go to stderr and are counted there: bench-planners' children end with _exit, which
# skips the exit status TSan would set. handle_segv=0: the tests' planners that segfault on
# purpose must die of the signal, not of TSan's report of it (slow enough to pass for a hang).
export TSAN_OPTIONS="second_deadlock_stack=1 handle_segv=0 ${TSAN_OPTIONS:-}"
status=0
# Left out: Planner.TheSameSeedGivesTheSamePath gives each plan 1 s of wall time, which planners
# instrumented by TSan (several times slower) can run out of; it tests seeds, not threads.
"$dir/tests/test_planning" --gtest_filter=-Planner.TheSameSeedGivesTheSamePath > "$out/tests.txt" 2>&1 || status=$?
echo "planning tests under TSan: exit $status, $(grep -c '^\[       OK \]' "$out/tests.txt") passed"
"$dir/panelsim" bench-planners worlds/tank.yaml --planners planners/default.yaml --runs 1 --time 0.5 --out "$out/bench" \
  > /dev/null 2> "$out/bench.txt" || status=$?
crashed=$(awk -F, 'NR > 1 && $5 == "crashed"' "$out/bench/runs.csv" 2> /dev/null | wc -l)
echo "bench-planners under TSan: $(tail -n +2 "$out/bench/runs.csv" 2> /dev/null | wc -l) runs, $crashed crashed"
# A report starts "WARNING: ThreadSanitizer: data race ..."; TSan failing to run at all says
# "ThreadSanitizer: ..." (an unsupported memory mapping, a fork it cannot follow): both fail.
reports=$(cat "$out/tests.txt" "$out/bench.txt" | grep -c 'ThreadSanitizer' || true)
echo "lines from ThreadSanitizer: $reports"
if [ "$reports" -gt 0 ]; then
  grep -h -A30 'ThreadSanitizer' "$out/tests.txt" "$out/bench.txt" | head -200
fi
[ "$status" -eq 0 ] && [ "$reports" -eq 0 ] && [ "$crashed" -eq 0 ]
