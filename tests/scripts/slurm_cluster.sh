# A one-node Slurm in a scratch folder, for the tests of scripts/study_slurm.sh. Source it, then
#   slurm_start DIR     writes a munge key and a slurm.conf under DIR, starts munged, slurmctld and
#                       slurmd in the foreground of background jobs (their pids in $SLURM_PIDS) and
#                       waits until the node is idle; exports SLURM_CONF for sbatch, squeue, ...
#   slurm_stop          stops those three daemons by pid (from an EXIT trap)
# DIR and its parents must be open to the munge user. It needs root (slurmd starts jobs as their user) and Debian's slurm-wlm and munge: without
# them slurm_start returns 77, which the caller reports as a skip. Nothing outside DIR is written
# and no daemon outlives the test. The recipe is in ../../shared/FACTS.md ("A one-node Slurm").
SLURM_PIDS=""
SLURM_SPOOL=""

slurm_log() { echo "slurm_cluster: $*" >&2; }

# Waits until `$@` succeeds, polling every 0.2 s, for at most $1 seconds of wall time (a deadline
# on the clock, not a count of polls: a slow poll, such as squeue on a busy machine, would stretch
# a count well past its limit); 1 with a message if never, or at once if a daemon died.
slurm_wait_for() {
  limit=$1; what=$2; shift 2
  deadline=$(($(date +%s) + limit))
  while ! "$@" >/dev/null 2>&1; do
    for pid in $SLURM_PIDS; do
      kill -0 "$pid" 2>/dev/null || { slurm_log "a daemon (pid $pid) died while waiting for $what"; return 1; }
    done
    if [ "$(date +%s)" -ge "$deadline" ]; then
      slurm_log "gave up after ${limit} s waiting for $what"
      return 1
    fi
    sleep 0.2
  done
}

slurm_node_idle() { sinfo --noheader --format=%T 2>/dev/null | grep -qx idle; }

slurm_start() {
  dir=$1
  for tool in munged slurmctld slurmd sbatch setpriv; do
    command -v "$tool" >/dev/null 2>&1 || { slurm_log "$tool is not installed (apt-get install slurm-wlm munge)"; return 77; }
  done
  [ "$(id -u)" -eq 0 ] || { slurm_log "needs root (slurmd starts jobs as their user)"; return 77; }
  id munge >/dev/null 2>&1 || { slurm_log "no munge user (apt-get install munge)"; return 77; }
  node=$(hostname)
  mkdir -p "$dir/munge" "$dir/socket" "$dir/state" "$dir/spool" "$dir/log"
  chmod 755 "$dir"
  head -c 1024 /dev/urandom > "$dir/munge/munge.key"
  chown munge:munge "$dir/munge" "$dir/socket" "$dir/munge/munge.key"
  chmod 700 "$dir/munge"
  chmod 755 "$dir/socket"  # munged wants everyone able to reach its socket, and no one else to write there
  chmod 400 "$dir/munge/munge.key"
  # munged as the munge user, as its package would run it; setpriv execs, so $! is munged.
  socket="$dir/socket/munge.socket"
  setpriv --reuid=munge --regid=munge --init-groups munged --foreground --socket="$socket" \
    --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed" \
    --log-file="$dir/munge/munged.log" > "$dir/munge/munged.out" 2>&1 &
  SLURM_PIDS="$!"
  slurm_wait_for 20 "munged's socket" test -S "$socket" || return 1
  cpus=$(nproc)
  cat > "$dir/slurm.conf" <<CONF
ClusterName=panelsim-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  SLURM_SPOOL="$dir/spool"
  slurmctld -D -i -f "$SLURM_CONF" > "$dir/log/slurmctld.out" 2>&1 &
  SLURM_PIDS="$SLURM_PIDS $!"
  slurm_wait_for 30 "slurmctld to answer" scontrol ping || { tail -5 "$dir/log/slurmctld.log" >&2; return 1; }
  slurmd -D -f "$SLURM_CONF" -N "$node" > "$dir/log/slurmd.out" 2>&1 &
  SLURM_PIDS="$SLURM_PIDS $!"
  slurm_wait_for 60 "node $node to be idle" slurm_node_idle || { tail -5 "$dir/log/slurmd.log" >&2; return 1; }
}

# A job step's slurmstepd leaves slurmd's process tree; it is gone when its socket in the spool is.
slurm_no_steps() { ! find "$SLURM_SPOOL" -maxdepth 1 -type s | grep -q .; }

slurm_stop() {
  # Jobs first, so that no slurmstepd is left reporting to daemons that are gone.
  if [ -n "$SLURM_PIDS" ] && [ -n "${SLURM_CONF:-}" ]; then
    scancel --quiet --user="$(id -un)" 2>/dev/null || true
    slurm_wait_for 60 "the job steps to end" slurm_no_steps || true
  fi
  # Newest first: slurmd, slurmctld, munged. TERM, then KILL whatever has not gone in 10 s.
  for pid in $(echo "$SLURM_PIDS" | tr ' ' '\n' | sed '1!G;h;$!d'); do
    kill -TERM "$pid" 2>/dev/null || true
  done
  for pid in $SLURM_PIDS; do
    tries=50
    while kill -0 "$pid" 2>/dev/null && [ "$tries" -gt 0 ]; do sleep 0.2; tries=$((tries - 1)); done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  SLURM_PIDS=""
}
