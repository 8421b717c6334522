# Starts a private, single-node Slurm cluster for one test, without systemd: munged as the munge
# user with its own key and socket, slurmctld and slurmd as root in the foreground on a generated
# slurm.conf, all under $SLURM_WORK on free loopback ports. Sourced by slurm_test.sh, which owns
# the EXIT trap and calls slurm_stop (daemons stopped by the pids this file recorded).
# Needs: root, slurm-wlm, munge, setpriv (util-linux), python3 (to find free ports).

SLURM_PIDS=()

# free_port: a TCP port on 127.0.0.1 nobody listens on right now.
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# wait_until SECONDS WHAT CMD...: polls CMD every 0.2 s; fails the test after SECONDS.
wait_until() {
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < deadline)) || fail "$what: not within $seconds s"
    sleep 0.2
  done
}

slurm_start() {
  local host
  host=$(hostname -s)
  local munge_dir=$SLURM_WORK/munge
  mkdir -p "$munge_dir" "$SLURM_WORK/state" "$SLURM_WORK/spool"
  # munged insists on a key only its user can read and on folders others cannot write.
  chmod 0755 "$SLURM_WORK"
  chown munge:munge "$munge_dir"
  chmod 0700 "$munge_dir"
  setpriv --reuid=munge --regid=munge --init-groups mungekey --create --keyfile "$munge_dir/munge.key"
  chmod 0600 "$munge_dir/munge.key"
  setpriv --reuid=munge --regid=munge --init-groups munged --foreground --force \
    --key-file "$munge_dir/munge.key" --socket "$munge_dir/munge.socket" \
    --pid-file "$munge_dir/munged.pid" --log-file "$munge_dir/munged.log" \
    --seed-file "$munge_dir/munged.seed" 2>"$SLURM_WORK/munged.err" &
  SLURM_PIDS+=($!)
  # The socket must be reachable by root's slurm daemons: its folder is munge's, 0700 → 0711.
  wait_until 10 "munged socket" test -S "$munge_dir/munge.socket"
  chmod 0711 "$munge_dir"

  local ctld_port slurmd_port
  ctld_port=$(free_port)
  slurmd_port=$(free_port)
  export SLURM_CONF=$SLURM_WORK/slurm.conf
  cat > "$SLURM_CONF" <<CONF
ClusterName=swingfree-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
# cred_expire is also how long a requeued job waits before it may start again (default 120 s).
AuthInfo=socket=$munge_dir/munge.socket,cred_expire=5
CredType=cred/munge
StateSaveLocation=$SLURM_WORK/state
SlurmdSpoolDir=$SLURM_WORK/spool
SlurmctldPidFile=$SLURM_WORK/slurmctld.pid
SlurmdPidFile=$SLURM_WORK/slurmd.pid
SlurmctldLogFile=$SLURM_WORK/slurmctld.log
SlurmdLogFile=$SLURM_WORK/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
JobRequeue=1
KillWait=5
MinJobAge=600
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  slurmctld -D -i -f "$SLURM_CONF" >"$SLURM_WORK/slurmctld.out" 2>&1 &
  SLURM_PIDS+=($!)
  slurmd -D -f "$SLURM_CONF" -N "$host" >"$SLURM_WORK/slurmd.out" 2>&1 &
  SLURM_PIDS+=($!)
  wait_until 30 "slurmctld answering" scontrol ping
  wait_until 30 "node idle" node_idle
}

node_idle() { sinfo -h -o %T | grep -qx idle; }

# Stops what slurm_start started, newest first, by pid; SIGKILL after 5 s.
slurm_stop() {
  local i pid
  for ((i = ${#SLURM_PIDS[@]} - 1; i >= 0; --i)); do
    pid=${SLURM_PIDS[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  SLURM_PIDS=()
}

# The logs of the daemons, for a failing test.
slurm_logs() {
  local f
  for f in munged.err munge/munged.log slurmctld.log slurmd.log slurmctld.out slurmd.out; do
    [[ -f "$SLURM_WORK/$f" ]] && { echo "--- $f" >&2; tail -15 "$SLURM_WORK/$f" >&2; }
  done
  return 0
}
