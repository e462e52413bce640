#!/bin/bash
# scripts/study_slurm.sh on a real one-node Slurm (tests/scripts/slurm_cluster.sh):
#   study_slurm_test.sh merge PANELSIM     2 shards of a small study and their merge job; the merged
#                                          rows must equal a one-process run of the same study
#   study_slurm_test.sh requeue PANELSIM   the same, with shard 1 requeued by Slurm once its first
#                                          trial is in: it resumes, and nothing is lost or duplicated
# Exit 77 (a skip) when Slurm cannot run here. Every wait is on a condition, bounded by wall time
# (the bounds add up to well under the CTest's TIMEOUT), and fails with what it was waiting for;
# the daemons are stopped by pid on any exit.
set -eu
mode=$1
panelsim=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/slurm_cluster.sh"

work=$(mktemp -d /tmp/panelsim_slurm_"$mode".XXXXXX)
chmod 755 "$work"  # munged, as the munge user, must reach its folder inside
cleanup() {
  status=$?
  slurm_stop
  if [ "$status" -eq 0 ] || [ "$status" -eq 77 ]; then rm -rf "$work"; else echo "kept $work for a look" >&2; fi
  exit "$status"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

status=0
slurm_start "$work/slurm" || status=$?
[ "$status" -eq 77 ] && { echo "SKIP: no Slurm here (see above)"; exit 77; }
[ "$status" -eq 0 ] || fail "the one-node Slurm did not start (logs in $work/slurm/log)"

# A small study: valve only, the encoder-offset grid of two levels, 2 trials per shard (3 when
# requeueing, so that the shard is requeued with work left to do).
trials=4
[ "$mode" = requeue ] && trials=6
cat > "$work/study.yaml" <<STUDY
world: $root/worlds/tank.yaml
tasks: valve
trials: $trials
seed: 11
factors:
  arm.encoders.offset: {levels: [0, 1deg]}
STUDY
out="$work/out"
submitted=$(CPUS_PER_TASK=1 PANELSIM="$panelsim" "$root/scripts/study_slurm.sh" "$work/study.yaml" 2 "$out")
echo "$submitted"
array=$(squeue --noheader --name=panelsim-study --format=%F | head -1)
[ -n "$array" ] || fail "no array job in the queue after: $submitted"

rows() { [ -f "$1" ] && tail -n +2 "$1" | grep -c . || echo 0; }
if [ "$mode" = requeue ]; then
  slurm_wait_for 300 "shard 1's first trial" sh -c "[ \$(tail -n +2 '$out/shard-1/trials.csv' 2>/dev/null | grep -c .) -ge 1 ]" ||
    fail "shard 1 wrote no trial (log: $(tail -3 "$out/logs/shard-1.log" 2>/dev/null))"
  before=$(rows "$out/shard-1/trials.csv")
  [ "$before" -lt 3 ] || fail "shard 1 finished before it could be requeued"
  scontrol requeue "${array}_1"
  # Slurm makes a requeued job eligible only 2 minutes later; release it sooner, as an admin may,
  # but not within the second its old run was killed: slurmd refuses a launch whose credential is
  # not newer (in whole seconds) than the job's revocation ("Job credential revoked"), and the
  # shard is then held for good, with the merge waiting on it. The kill came before the job was
  # pending again, so a start one second after that is always later than the revocation.
  slurm_wait_for 60 "shard 1 to be pending again" sh -c "scontrol show job '${array}_1' | grep -q JobState=PENDING" ||
    fail "shard 1 was not requeued: $(scontrol show job "${array}_1" | grep -o 'JobState=[^ ]*')"
  scontrol update jobid="${array}_1" StartTime=now+1
  echo "requeued shard 1 after $before of its 3 trials"
fi

# The merge job runs once both shards succeeded; wait for it to leave the queue. A job that can
# never run (a shard held after a failed launch, a merge whose dependency can no longer be met)
# ends the wait at once with what it is, rather than when the wait gives up.
never_runs() { squeue --noheader --format='%i %j %T %r' | grep -i -E 'held|_hold|special_exit|DependencyNeverSatisfied'; }
finished_or_stuck() { [ -z "$(squeue --noheader --name=panelsim-merge,panelsim-study)" ] || never_runs; }
slurm_wait_for 600 "the merge job to finish" finished_or_stuck || fail "the study did not finish: $(squeue)"
stuck=$(never_runs || true)
[ -z "$stuck" ] || fail "a job of the study can never run: $stuck (shard logs: $(tail -n 2 "$out"/logs/shard-*.log 2>/dev/null))"
[ -f "$out/merged/trials.csv" ] || fail "no merged trials.csv (merge log: $(cat "$out/logs/merge.log" 2>/dev/null))"

# The reference: one process, the same study.
"$panelsim" study "$work/study.yaml" --threads 1 --out "$work/reference" > "$work/reference.log" 2>&1 ||
  fail "the one-process run failed: $(tail -3 "$work/reference.log")"
# Rows without their last column (wall time), in index order.
strip() { tail -n +2 "$1" | sed 's/,[^,]*$//' | sort -t, -k1,1n; }
[ "$(strip "$out/merged/trials.csv" | wc -l)" -eq "$trials" ] || fail "the merged study has $(strip "$out/merged/trials.csv" | wc -l) rows, not $trials"
diff <(strip "$work/reference/trials.csv") <(strip "$out/merged/trials.csv") || fail "the merged rows differ from a one-process run"
for k in 1 2; do
  dups=$(tail -n +2 "$out/shard-$k/trials.csv" | cut -d, -f1 | sort | uniq -d)
  [ -z "$dups" ] || fail "shard $k ran trials $dups twice"
done
if [ "$mode" = requeue ]; then
  restarts=$(scontrol show job "${array}_1" 2>/dev/null | grep -o 'Restarts=[0-9]*' | cut -d= -f2)
  [ "${restarts:-1}" -ge 1 ] || fail "shard 1 was not restarted (Restarts=$restarts)"
  grep -q "skipped [1-9][0-9]* already done" "$out/logs/shard-1.log" || fail "shard 1 did not resume: $(tail -3 "$out/logs/shard-1.log")"
fi
echo "PASS: $mode: $trials merged rows equal the one-process run"
