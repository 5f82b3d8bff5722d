#!/usr/bin/env bash
# A single-node Slurm cluster on localhost for the sweep's sharding test (dsn~sweep-runs~1):
# munged, slurmctld and slurmd from a minimal slurm.conf in a scratch folder, as root, without
# systemd. Usage: tests/slurm/local_cluster.sh start|stop WORKDIR
# `start` prints the environment to use (SLURM_CONF=...) and waits until the node is idle.
set -euo pipefail
action=$1
work=$2
conf=${work}/slurm.conf
case ${action} in
  start)
    mkdir -p "${work}"/{state,spool,log,munge}
    chmod 700 "${work}/munge"
    host=$(hostname -s)
    cpus=$(nproc)
    cat > "${conf}" <<CONF
ClusterName=andi-test
SlurmctldHost=${host}(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CryptoType=crypto/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=${work}/state
SlurmdSpoolDir=${work}/spool
SlurmctldPidFile=${work}/slurmctld.pid
SlurmdPidFile=${work}/slurmd.pid
SlurmctldLogFile=${work}/log/slurmctld.log
SlurmdLogFile=${work}/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=${host} NodeAddr=127.0.0.1 CPUs=${cpus} State=UNKNOWN
PartitionName=test Nodes=${host} Default=YES MaxTime=INFINITE State=UP
CONF
    # munge: a key of our own, its own socket and pid file, so a system munged is not disturbed.
    if [ ! -f "${work}/munge/munge.key" ]; then
      dd if=/dev/urandom of="${work}/munge/munge.key" bs=1024 count=1 status=none
      chmod 400 "${work}/munge/munge.key"
    fi
    mkdir -p /run/munge
    munged --force --key-file="${work}/munge/munge.key" --socket=/run/munge/munge.socket.2 \
      --pid-file="${work}/munge/munged.pid" --log-file="${work}/munge/munged.log" --seed-file="${work}/munge/seed"
    export SLURM_CONF=${conf}
    slurmctld -f "${conf}"
    slurmd -f "${conf}"
    for _ in $(seq 1 60); do
      if sinfo -h -o %t 2>/dev/null | grep -q idle; then echo "SLURM_CONF=${conf}"; exit 0; fi
      sleep 1
    done
    echo "local_cluster: the node did not become idle in 60 s" >&2
    tail -20 "${work}/log/slurmctld.log" "${work}/log/slurmd.log" >&2 || true
    exit 1
    ;;
  stop)
    for pid in "${work}/slurmd.pid" "${work}/slurmctld.pid" "${work}/munge/munged.pid"; do
      [ -f "${pid}" ] && kill "$(cat "${pid}")" 2>/dev/null || true
    done
    ;;
  *) echo "usage: $0 start|stop WORKDIR" >&2; exit 2 ;;
esac
