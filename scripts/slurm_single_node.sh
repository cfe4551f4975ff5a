#!/usr/bin/env bash
# A single-node SLURM on this machine, for running the workflow through profiles/slurm/ (README,
# "Run on a cluster") and for CI's cluster step. Debian's packages, no systemd, no cgroups:
#
#     scripts/slurm_single_node.sh start     # install (if needed), configure, start; ready when the node is idle
#     scripts/slurm_single_node.sh status    # the daemons it started, and sinfo
#     scripts/slurm_single_node.sh stop      # cancel the cluster's jobs, stop what start started, nothing else
#
# As root (apt-get, daemons as SlurmUser=root). Its state (pidfiles, logs, spool) is in
# $EBAJA_SLURM_DIR (default /var/tmp/ebaja-slurm). `stop` ends only the processes whose ids
# `start` recorded there, and each only while it still is that daemon (/proc/<pid>/comm): a munged
# that was already running is used and left alone, and so is any other process. The config goes to
# /etc/slurm/slurm.conf, where the clients look, marked as this script's; a slurm.conf without the
# mark (a real site's) is never overwritten: start refuses. The daemons talk over 127.0.0.1 only.
# Two callers on one machine (two CI runs) share the one cluster: `start` records who started it
# ($EBAJA_SLURM_OWNER, default "manual"; .ci/run sets its own), a later `start` finds it up and uses it,
# and `stop` ends it only for the caller that started it.
#
# The settings, from a trial on a container of this kind (issue 14): proctrack/linuxproc, task/none,
# jobacct_gather/none (no cgroups), no accounting storage (so no sacct: the profile polls with
# squeue), MinJobAge=300 (squeue must still show a job that ended when Snakemake asks; the slurm
# executor plugin requires MinJobAge >= 3 x its init_seconds_before_status_checks).
set -euo pipefail

STATE=${EBAJA_SLURM_DIR:-/var/tmp/ebaja-slurm}
OWNER=${EBAJA_SLURM_OWNER:-manual}
CONF=/etc/slurm/slurm.conf
MARK="# written by ebaja-powertrain scripts/slurm_single_node.sh: stop removes it"
PACKAGES=(slurmctld slurmd slurm-client slurm-wlm-basic-plugins munge)
DAEMONS=(slurmd slurmctld munged)   # the order stop ends them in

say() { echo "slurm_single_node: $*"; }
die() { echo "slurm_single_node: $*" >&2; exit 1; }

# The pid in $STATE/<name>.pid if that process is still the daemon <name> that start launched (its
# command name; not /proc/<pid>/exe, which is Debian's slurmd-wlm behind the slurmd alternative).
ours() {
    local name=$1 pid comm
    [[ -s $STATE/$name.pid ]] || return 1
    pid=$(<"$STATE/$name.pid")
    [[ $pid =~ ^[0-9]+$ ]] || return 1
    comm=$(cat "/proc/$pid/comm" 2>/dev/null) || return 1
    [[ $comm == "$name" ]] || return 1
    echo "$pid"
}

install_packages() {
    local missing=0 cmd
    for cmd in slurmctld slurmd sinfo sbatch squeue munged; do
        command -v "$cmd" >/dev/null || missing=1
    done
    ((missing)) || return 0
    local t=$SECONDS
    export DEBIAN_FRONTEND=noninteractive
    # a fresh machine's package lists may be missing or old: update once if the install fails
    if ! apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}" >"$STATE/apt.log" 2>&1; then
        apt-get update -qq >>"$STATE/apt.log" 2>&1
        apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}" >>"$STATE/apt.log" 2>&1 \
            || die "apt-get install ${PACKAGES[*]} failed; see $STATE/apt.log"
    fi
    say "installed ${PACKAGES[*]} in $((SECONDS - t)) s ($(dpkg-query -W -f '${Version}' slurmctld))"
}

write_conf() {
    if [[ -e $CONF ]] && ! grep -qF "$MARK" "$CONF"; then
        die "$CONF exists and is not this script's (no mark line): refusing to replace a site's config"
    fi
    local node cpus
    # this machine as slurmd sees it: NodeName=<host> CPUs=... RealMemory=...
    node=$(slurmd -C | head -1)
    cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$node")
    mkdir -p /etc/slurm "$STATE/ctld" "$STATE/slurmd"
    cat >"$CONF.new" <<EOF
$MARK
ClusterName=ebaja
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
# a container without systemd or cgroups
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# a finished job stays visible to squeue for 300 s (the profile polls with squeue, not sacct)
MinJobAge=300
ReturnToService=2
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/slurmd
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=main Nodes=$(hostname -s) Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
    mv "$CONF.new" "$CONF"
    say "wrote $CONF: one node, $cpus CPUs, partition main"
}

start_munge() {
    if munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
        say "munged already runs (not started here, so stop leaves it)"
        return 0
    fi
    [[ -s /etc/munge/munge.key ]] || runuser -u munge -- mungekey --create
    install -d -o munge -g munge -m 0755 /run/munge
    runuser -u munge -- munged
    local pid
    for _ in $(seq 50); do
        [[ -s /run/munge/munged.pid ]] && break
        sleep 0.1
    done
    pid=$(</run/munge/munged.pid) || die "munged did not start; see /var/log/munge/munged.log"
    echo "$pid" >"$STATE/munged.pid"
    ours munged >/dev/null || die "munged did not start; see /var/log/munge/munged.log"
}

cmd_start() {
    local t0=$SECONDS
    [[ $(id -u) == 0 ]] || die "run as root (apt-get, and the daemons run as SlurmUser=root)"
    mkdir -p "$STATE"
    if ours slurmctld >/dev/null && ours slurmd >/dev/null; then
        say "already running (pids $(ours slurmctld), $(ours slurmd)), started by '$(cat "$STATE/owner" 2>/dev/null)': used as it is"
        return 0
    fi
    install_packages
    local t1=$SECONDS
    write_conf
    start_munge
    ours slurmctld >/dev/null || slurmctld -c
    ours slurmd >/dev/null || slurmd
    # ready when the node is idle
    local state=""
    for _ in $(seq 120); do
        state=$(sinfo -h -N -o %t 2>/dev/null | head -1 || true)
        [[ $state == idle ]] && break
        sleep 0.5
    done
    [[ $state == idle ]] || die "the node is '${state:-not reported}' after 60 s; see $STATE/slurmctld.log, $STATE/slurmd.log"
    echo "$OWNER" >"$STATE/owner"
    say "up in $((SECONDS - t0)) s ($((SECONDS - t1)) s after the install): $(sinfo -h -o '%P %D node(s) %c CPUs %m MB %t')"
}

cmd_stop() {
    local t0=$SECONDS pid stopped=() owner
    owner=$(cat "$STATE/owner" 2>/dev/null || true)
    if [[ -n $owner && $owner != "$OWNER" ]] && ours slurmctld >/dev/null; then
        say "left running: started by '$owner', not by this caller ('$OWNER'; EBAJA_SLURM_OWNER=$owner stops it)"
        return 0
    fi
    # the cluster's own jobs first (all of them are this cluster's: it is ours), so no job step outlives slurmd
    if ours slurmctld >/dev/null; then
        local jobs
        jobs=$(squeue -h -o %i 2>/dev/null || true)
        if [[ -n $jobs ]]; then
            # shellcheck disable=SC2086
            scancel $jobs || true
            for _ in $(seq 60); do
                [[ -z $(squeue -h -t running,completing -o %i 2>/dev/null) ]] && break
                sleep 0.5
            done
        fi
    fi
    for name in "${DAEMONS[@]}"; do
        pid=$(ours "$name") || { rm -f "$STATE/$name.pid"; continue; }
        kill -TERM "$pid"
        for _ in $(seq 100); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.1
        done
        if kill -0 "$pid" 2>/dev/null; then
            kill -KILL "$pid"
        fi
        rm -f "$STATE/$name.pid"
        stopped+=("$name ($pid)")
    done
    if [[ -e $CONF ]] && grep -qF "$MARK" "$CONF"; then
        rm -f "$CONF"
    fi
    rm -f "$STATE/owner"
    say "stopped ${stopped[*]:-nothing (none of its daemons ran)} in $((SECONDS - t0)) s"
}

cmd_status() {
    local name pid
    for name in munged slurmctld slurmd; do
        if pid=$(ours "$name"); then say "$name: running, pid $pid"; else say "$name: not started by this script"; fi
    done
    command -v sinfo >/dev/null && sinfo 2>&1 || true
}

case ${1:-} in
    start) cmd_start ;;
    stop) cmd_stop ;;
    status) cmd_status ;;
    *) die "usage: $0 start|stop|status" ;;
esac
