#!/usr/bin/env bash
# A real single-node Slurm cluster on localhost, from Debian 12's packages, for gaitsim's
# tests and CI. Nothing is mocked: munged, mariadbd, slurmdbd, slurmctld and slurmd all run,
# so sbatch/squeue/scancel/sacct behave as on a site cluster (Slurm 22.05).
#
#   tools/slurm/local-cluster.sh install   # apt-get the packages that are missing
#   tools/slurm/local-cluster.sh start     # the same, then write config, start the daemons
#                                          # and wait until the node is idle
#   source /tmp/gaitsim-slurm/env.sh       # SLURM_CONF for sbatch, squeue, sacct, ...
#   tools/slurm/local-cluster.sh status
#   tools/slurm/local-cluster.sh stop      # cancels leftover jobs, stops the daemons
#
# All config, keys, spool, logs, pid files and the accounting database live in one state
# directory (GAITSIM_SLURM_DIR, default /tmp/gaitsim-slurm); nothing is written to /etc.
# It runs as root, like CI: slurmd must be root to start jobs, and the daemons run as root
# too so no file has to change owner. See docs/slurm.md for the settings and why.
set -euo pipefail

DIR=${GAITSIM_SLURM_DIR:-/tmp/gaitsim-slurm}
# slurmctld, slurmd, slurmdbd and the database listen on 127.0.0.1 at PORT..PORT+3;
# 6817-6819 are Slurm's usual ports, override if a real Slurm runs on this machine.
PORT=${GAITSIM_SLURM_PORT:-6817}
TIMEOUT=${GAITSIM_SLURM_TIMEOUT:-60}
NODE=$(hostname -s)
CPUS=$(nproc)
CLUSTER=gaitsim

CONF=$DIR/etc/slurm.conf
MUNGE_SOCKET=$DIR/munge/munge.socket.2
DB_SOCKET=$DIR/mariadb/mariadbd.sock
DB_PORT=$((PORT + 3))
# slurmdbd's database login: local only (127.0.0.1, a port of our own), test data only
DB_USER=slurm
DB_PASS=gaitsim-local

# Debian 12 packages: the three Slurm daemons' packages (slurm-client brings sbatch, sacct,
# ...), munge for authentication, and slurmdbd + mariadb-server so that plain `sacct` works
# exactly as on a site cluster (jobcomp/filetxt would need `sacct --completion` instead).
PACKAGES=(slurmctld slurmd slurm-client munge slurmdbd mariadb-server)

# daemon name (as in /proc/PID/comm) and its pid file, in the order they start
DAEMONS=(munged mariadbd slurmdbd slurmctld slurmd)
declare -A PIDFILE=(
  [munged]=$DIR/munge/munged.pid
  [mariadbd]=$DIR/mariadb/mariadbd.pid
  [slurmdbd]=$DIR/run/slurmdbd.pid
  [slurmctld]=$DIR/run/slurmctld.pid
  [slurmd]=$DIR/run/slurmd.pid
)

say() { echo "local-cluster: $*"; }
die() { echo "local-cluster: error: $*" >&2; exit 1; }

need_root() {
  [[ $EUID -eq 0 ]] || die "run as root (slurmd must be root to start jobs as their user)"
}

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }

# One start/stop/install at a time per state dir (tests may call start from several
# processes); the lock is released when this script exits (daemons do not inherit it).
LOCKED=
lock() {
  [[ -z $LOCKED ]] || return 0
  mkdir -p "$DIR"
  exec 9> "$DIR/.lock"
  flock -w 300 9 || die "another local-cluster.sh has held $DIR/.lock for 5 minutes"
  LOCKED=1
}

cmd_install() {
  need_root
  lock
  local missing=() p
  for p in "${PACKAGES[@]}"; do installed "$p" || missing+=("$p"); done
  if [[ ${#missing[@]} -eq 0 ]]; then
    say "packages already installed: ${PACKAGES[*]}"
    return 0
  fi
  say "installing: ${missing[*]}"
  # Package scripts would start system-wide munge/mariadb/slurm daemons with /etc config;
  # we run our own, so deny service starts during the install (Debian's policy-rc.d
  # mechanism), unless the image already has a policy (container images do: exit 101).
  local policy=/usr/sbin/policy-rc.d
  if [[ ! -e $policy ]]; then
    printf '#!/bin/sh\nexit 101\n' > "$policy"
    chmod 755 "$policy"
    # shellcheck disable=SC2064  # the path is fixed now, on purpose
    trap "rm -f $policy" EXIT
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# --- daemons and their pid files ---------------------------------------------------------

# A process that has exited but is not yet reaped (a zombie) counts as gone: our daemons'
# parent is PID 1, which in a container may reap them only every few seconds.
alive() {
  local stat
  stat=$(cat "/proc/$1/stat" 2> /dev/null) || return 1
  stat=${stat##*) }
  [[ ${stat:0:1} != Z ]]
}

# PID of a daemon we started, if it is still that daemon (the state dir can outlive a
# reboot, and a stale pid file must not make us signal an unrelated process).
daemon_pid() {
  local name=$1 file=${PIDFILE[$1]} pid
  [[ -s $file ]] || return 1
  pid=$(tr -dc 0-9 < "$file")
  if [[ -n $pid && $(cat "/proc/$pid/comm" 2> /dev/null) == "$name" ]] && alive "$pid"; then
    echo "$pid"
  else
    return 1
  fi
}

up() { daemon_pid "$1" > /dev/null; }

# wait_for SECONDS DESCRIPTION COMMAND...: poll COMMAND every 0.2 s until it succeeds
wait_for() {
  local secs=$1 what=$2 i
  shift 2
  for ((i = 0; i < secs * 5; i++)); do
    if "$@" > /dev/null 2>&1; then return 0; fi
    sleep 0.2
  done
  fail "$what did not happen within ${secs} s"
}

# On a failed start: say what failed, show the end of each daemon's log (without the
# harmless PMIx plugin complaints), and leave the daemons as they are for a look.
fail() {
  local f
  for f in munge/munged.log log/mariadb.log log/slurmdbd.log log/slurmctld.log log/slurmd.log; do
    [[ -s $DIR/$f ]] || continue
    echo "---- last lines of $DIR/$f" >&2
    grep -v 'pmix' "$DIR/$f" | tail -n 15 >&2 || true
  done
  echo "local-cluster: error: $* (logs above; '$0 stop' stops what did start)" >&2
  exit 1
}

# Run a daemon's command detached from us: stdin from /dev/null, output to its .out log,
# and no other inherited descriptor (our lock, a caller's pipe). A caller that captures our
# output (cargo test, `| tee`) would otherwise wait for the daemon to close the pipe.
# `detach NAME CMD...` waits for CMD (for daemons that fork themselves); `detach --bg`
# leaves CMD running in the background (mariadbd stays in the foreground).
detach() {
  local bg=
  if [[ $1 == --bg ]]; then bg=1; shift; fi
  local name=$1
  shift
  if [[ -n $bg ]]; then
    _detached "$@" < /dev/null >> "$DIR/log/$name.out" 2>&1 &
  else
    (_detached "$@") < /dev/null >> "$DIR/log/$name.out" 2>&1
  fi
}

# Only ever runs in a forked child (above), which it replaces with CMD: no shell stays
# between us and the daemon holding a descriptor.
_detached() {
  local fd
  for fd in "/proc/$BASHPID/fd/"*; do
    fd=${fd##*/}
    if [[ $fd -gt 2 ]]; then eval "exec $fd>&-" 2> /dev/null || true; fi
  done
  exec setsid "$@"
}

# --- configuration -----------------------------------------------------------------------

# RealMemory must not exceed what slurmd sees or the node is refused; keep it modest.
real_memory_mb() {
  local total
  total=$(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo)
  echo $((total < 4096 ? total * 9 / 10 : 4096))
}

write_config() {
  mkdir -p "$DIR"/{etc,run,log,spool/slurmctld,spool/slurmd}
  # munged insists that everyone may traverse its socket's directory
  mkdir -p "$DIR/munge" && chmod 755 "$DIR/munge"
  mkdir -p "$DIR/mariadb" && chmod 700 "$DIR/mariadb"

  cat > "$CONF" <<EOF
# Written by tools/slurm/local-cluster.sh; rewritten on every start.
ClusterName=$CLUSTER
# Address by IP so that the hostname need not resolve; NodeName is \`hostname -s\`.
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=root
SlurmdUser=root

# Our own munged: AuthInfo for daemons and clients, AccountingStoragePass for the
# slurmctld->slurmdbd and sacct->slurmdbd connections (they ignore AuthInfo).
# cred_expire (default 120 s) is also how long a requeued job waits before it may start
# again; 20 s keeps requeue tests short and still leaves slurmd time to launch a step.
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$MUNGE_SOCKET,cred_expire=20

StateSaveLocation=$DIR/spool/slurmctld
SlurmdSpoolDir=$DIR/spool/slurmd
SlurmctldPidFile=${PIDFILE[slurmctld]}
SlurmdPidFile=${PIDFILE[slurmd]}
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
MailProg=/bin/true

# No systemd and no cgroup control in a container: track job processes through /proc,
# no CPU binding, and gather usage (MaxRSS, CPU time for sacct) from /proc too.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/linux
MpiDefault=none

# CPUs are the consumable, so two 1-CPU jobs share the node; memory is not enforced.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU

# Real accounting through slurmdbd, so plain sacct reports Start/End/State/ExitCode.
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=127.0.0.1
AccountingStoragePort=$((PORT + 2))
AccountingStoragePass=$MUNGE_SOCKET
JobCompType=jobcomp/none

# A node that was down comes back by itself once slurmd registers.
ReturnToService=2
# Batch jobs may be requeued (scontrol requeue, node failure).
JobRequeue=1
# Seconds between SIGTERM and SIGKILL when a job is cancelled or hits its time limit.
KillWait=10
# Finished jobs leave slurmctld's memory (squeue/scontrol) after 30 s; sacct keeps them.
# (After that, a new job's --dependency on such a job counts as met, even afterok on a
# failed one: Slurm only knows the jobs it still holds.)
MinJobAge=30
# Schedule at once on submit and on job end (no batching delay), and rerun the full
# scheduler and backfill every few seconds, so dependent jobs start soon after their parent.
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_interval=5,bf_interval=5
# Jobs whose dependency can never be met are cancelled (Slurm 22.05 would leave them
# pending forever with reason DependencyNeverSatisfied).
DependencyParameters=kill_invalid_depend

NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$(real_memory_mb) State=UNKNOWN
PartitionName=debug Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF

  # slurmdbd reads slurmdbd.conf from slurm.conf's directory; it must be mode 600.
  (umask 077 && cat > "$DIR/etc/slurmdbd.conf" <<EOF
# Written by tools/slurm/local-cluster.sh; rewritten on every start.
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
DbdHost=$NODE
DbdAddr=127.0.0.1
DbdPort=$((PORT + 2))
SlurmUser=root
PidFile=${PIDFILE[slurmdbd]}
LogFile=$DIR/log/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$DB_PORT
StorageUser=$DB_USER
StoragePass=$DB_PASS
StorageLoc=slurm_acct_db
EOF
  )

  cat > "$DIR/env.sh" <<EOF
# Source this to use the local test cluster (tools/slurm/local-cluster.sh).
export SLURM_CONF=$CONF
export GAITSIM_SLURM_DIR=$DIR
# munged's socket; Slurm finds it through SLURM_CONF, the munge/unmunge tools need
# --socket="\$GAITSIM_MUNGE_SOCKET".
export GAITSIM_MUNGE_SOCKET=$MUNGE_SOCKET
EOF
}

# --- starting ----------------------------------------------------------------------------

start_munged() {
  if up munged; then return 0; fi
  if [[ ! -s $DIR/munge/munge.key ]]; then
    mungekey --create --keyfile="$DIR/munge/munge.key"
  fi
  chmod 400 "$DIR/munge/munge.key"
  rm -f "$MUNGE_SOCKET" "$MUNGE_SOCKET.lock"
  detach munged munged --key-file="$DIR/munge/munge.key" --socket="$MUNGE_SOCKET" \
    --pid-file="${PIDFILE[munged]}" --log-file="$DIR/munge/munged.log" \
    --seed-file="$DIR/munge/munged.seed" || fail "munged did not start"
  wait_for 10 "munged answering" sh -c "munge -n --socket='$MUNGE_SOCKET' | unmunge --socket='$MUNGE_SOCKET'"
}

db() { mariadb --no-defaults --protocol=socket --socket="$DB_SOCKET" --user=root "$@"; }

start_mariadbd() {
  if up mariadbd; then return 0; fi
  # --no-defaults: ignore /etc/mysql, the database is ours alone (own datadir, socket, port)
  if [[ ! -d $DIR/mariadb/data/mysql ]]; then
    mariadb-install-db --no-defaults --datadir="$DIR/mariadb/data" --user=root \
      --auth-root-authentication-method=socket --skip-test-db \
      > "$DIR/log/mariadb-install.log" 2>&1 \
      || { tail -n 20 "$DIR/log/mariadb-install.log" >&2; fail "mariadb-install-db failed"; }
  fi
  detach --bg mariadbd mariadbd --no-defaults --datadir="$DIR/mariadb/data" --user=root \
    --socket="$DB_SOCKET" --pid-file="${PIDFILE[mariadbd]}" --log-error="$DIR/log/mariadb.log" \
    --bind-address=127.0.0.1 --port="$DB_PORT" --skip-name-resolve \
    --innodb-buffer-pool-size=512M --innodb-log-file-size=64M --innodb-lock-wait-timeout=900
  wait_for 30 "mariadbd answering" mariadb-admin --no-defaults --socket="$DB_SOCKET" --user=root ping
  db -e "CREATE USER IF NOT EXISTS '$DB_USER'@'127.0.0.1' IDENTIFIED BY '$DB_PASS';
         GRANT ALL ON slurm_acct_db.* TO '$DB_USER'@'127.0.0.1';" \
    || fail "could not create the database user for slurmdbd"
}

start_slurmdbd() {
  if up slurmdbd; then return 0; fi
  detach slurmdbd env SLURM_CONF="$CONF" slurmdbd || fail "slurmdbd did not start"
  # it creates its tables on first start; sacctmgr answers once it listens
  wait_for 60 "slurmdbd answering" env SLURM_CONF="$CONF" sacctmgr -n list cluster
}

start_slurm() {
  if ! up slurmctld; then
    detach slurmctld slurmctld -f "$CONF" || fail "slurmctld did not start"
  fi
  if ! up slurmd; then
    detach slurmd slurmd -f "$CONF" -N "$NODE" || fail "slurmd did not start"
  fi
}

# The node's state as slurmctld sees it: idle, mixed, allocated, or e.g. "idle*" (the *
# means slurmd has not registered yet), down, drained.
node_state() { SLURM_CONF=$CONF sinfo -h -N -n "$NODE" -o '%T' 2>/dev/null; }

node_ready() { [[ $(node_state) =~ ^(idle|mixed|allocated|completing)$ ]]; }

healthy() {
  local d
  for d in "${DAEMONS[@]}"; do up "$d" || return 1; done
  node_ready
}

any_up() {
  local d
  for d in "${DAEMONS[@]}"; do up "$d" && return 0; done
  return 1
}

# (nothing yet on a first start: the sum of no text)
config_sum() { { cat "$CONF" "$DIR/etc/slurmdbd.conf" 2> /dev/null || true; } | md5sum; }

print_env() {
  say "ready: node $NODE ($CPUS CPUs), partition debug; state in $DIR"
  echo "# use it with:  source $DIR/env.sh   (or these lines)"
  grep '^export' "$DIR/env.sh"
}

cmd_start() {
  need_root
  lock
  # a fresh machine (CI) has none of the packages: install them first
  local p
  for p in "${PACKAGES[@]}"; do
    installed "$p" || { cmd_install; break; }
  done
  # sockets live in sun_path (108 bytes)
  [[ ${#MUNGE_SOCKET} -lt 100 && ${#DB_SOCKET} -lt 100 ]] \
    || die "GAITSIM_SLURM_DIR is too long for a socket path: $DIR"
  local before d
  before=$(config_sum)
  write_config
  if [[ $(config_sum) != "$before" ]] && any_up; then
    # daemons started from an older config (this script changed, or nproc, hostname...)
    say "configuration changed since the cluster started: restarting it"
    cmd_stop
  elif healthy; then
    say "already running and healthy"
    print_env
    return 0
  fi
  # Each start_* below leaves a daemon that is already running alone, so a cluster with
  # one daemon gone gets just that one back, and its jobs go on.
  for d in "${DAEMONS[@]}"; do up "$d" || say "starting $d"; done
  start_munged
  start_mariadbd
  start_slurmdbd
  start_slurm
  local i state
  for ((i = 0; i < TIMEOUT * 2; i++)); do
    node_ready && break
    state=$(node_state || true)
    # a node drained by an earlier run (e.g. an unkillable job) would never become idle
    if [[ $state == drain* ]]; then
      SLURM_CONF=$CONF scontrol update NodeName="$NODE" State=RESUME || true
    fi
    for d in slurmctld slurmd; do up "$d" || fail "$d exited during start-up"; done
    sleep 0.5
  done
  node_ready || fail "node $NODE not idle after ${TIMEOUT} s (sinfo: '$(node_state || true)')"
  print_env
}

# --- stopping ----------------------------------------------------------------------------

stop_daemon() {
  local name=$1 pid i
  pid=$(daemon_pid "$name") || { rm -f "${PIDFILE[$name]}"; return 0; }
  kill -TERM "$pid" 2> /dev/null || true
  for ((i = 0; i < 150; i++)); do
    alive "$pid" || break
    sleep 0.2
  done
  if alive "$pid"; then
    say "$name ($pid) did not stop in 30 s, killing it"
    kill -KILL "$pid" 2> /dev/null || true
  fi
  rm -f "${PIDFILE[$name]}"
  say "stopped $name ($pid)"
}

cmd_stop() {
  need_root
  lock
  local jobs i
  # Jobs' processes (slurmstepd and below) outlive slurmd, so cancel jobs first while the
  # controller still runs; their SIGTERM..SIGKILL grace is KillWait (10 s).
  if up slurmctld; then
    jobs=$(SLURM_CONF=$CONF squeue -h -o '%A' 2> /dev/null || true)
    if [[ -n $jobs ]]; then
      say "cancelling jobs: ${jobs//$'\n'/ }"
      # shellcheck disable=SC2086
      SLURM_CONF=$CONF scancel $jobs || true
      for ((i = 0; i < 100; i++)); do
        [[ -z $(SLURM_CONF=$CONF squeue -h -o '%A' 2> /dev/null) ]] && break
        sleep 0.2
      done
    fi
  fi
  for ((i = ${#DAEMONS[@]} - 1; i >= 0; i--)); do stop_daemon "${DAEMONS[i]}"; done
}

# --- status ------------------------------------------------------------------------------

cmd_status() {
  local d pid all=0
  for d in "${DAEMONS[@]}"; do
    if pid=$(daemon_pid "$d"); then
      printf '%-10s up (pid %s)\n' "$d" "$pid"
    else
      printf '%-10s down\n' "$d"
      all=1
    fi
  done
  if up slurmctld; then
    SLURM_CONF=$CONF sinfo || all=1
    node_ready || all=1
  fi
  return $all
}

case ${1:-} in
  install) cmd_install ;;
  start) cmd_start ;;
  stop) cmd_stop ;;
  status) cmd_status ;;
  *)
    echo "usage: $0 install|start|stop|status  (state in \$GAITSIM_SLURM_DIR, default /tmp/gaitsim-slurm)" >&2
    exit 2
    ;;
esac
