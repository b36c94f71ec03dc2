#!/usr/bin/env bash
# A single-node Slurm cluster in a folder, for the campaign tests (label "cluster"):
#   bash tools/slurm_test_cluster.sh start DIR   starts munged, slurmctld and slurmd configured in
#                                                DIR (DIR/slurm.conf; export SLURM_CONF=DIR/slurm.conf)
#   bash tools/slurm_test_cluster.sh stop DIR    stops them (by the pid files in DIR)
# Needs root and Debian's slurm-wlm and munge (tools/setup.sh --tests). munged wants /run/munge
# and its key and log folders owned by the munge user (every folder above DIR must be
# searchable by that user); slurmd is named by `hostname`; in a
# container without cgroups proctrack/linuxproc and task/none work as root.
set -euo pipefail
action=${1:?usage: slurm_test_cluster.sh start|stop DIR}
dir=${2:?usage: slurm_test_cluster.sh start|stop DIR}
dir=$(cd "$dir" && pwd)

stop() {
  for name in slurmd slurmctld munged; do
    if [ -f "$dir/$name.pid" ]; then
      pid=$(cat "$dir/$name.pid")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
      rm -f "$dir/$name.pid"
    fi
  done
}

if [ "$action" = stop ]; then stop; exit 0; fi
[ "$action" = start ] || { echo "slurm_test_cluster: unknown action '$action'" >&2; exit 2; }

host=$(hostname)
cpus=$(nproc)
# Ports from the folder's name, so that clusters of parallel test runs do not collide.
port=$((20000 + $(printf '%s' "$dir" | cksum | cut -d' ' -f1) % 20000))

install -d -o munge -g munge -m 0755 /run/munge
chmod 0755 "$dir"  # munged checks every folder above its socket
install -d -o munge -g munge -m 0700 "$dir/munge"
install -d -o munge -g munge -m 0755 "$dir/munge-socket"
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chown munge:munge "$dir/munge/munge.key"
chmod 0400 "$dir/munge/munge.key"
runuser -u munge -- /usr/sbin/munged --key-file="$dir/munge/munge.key" --socket="$dir/munge-socket/munge.socket" \
  --pid-file="$dir/munge-socket/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"
for _ in $(seq 50); do [ -f "$dir/munge-socket/munged.pid" ] && break; sleep 0.1; done
cp "$dir/munge-socket/munged.pid" "$dir/munged.pid"

mkdir -p "$dir/state" "$dir/spool"
cat > "$dir/slurm.conf" <<CONF
ClusterName=formflight-test
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge-socket/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
MaxArraySize=10001
MinJobAge=5
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
/usr/sbin/slurmctld -i
/usr/sbin/slurmd -N "$host"
# Ready when the node accepts jobs.
for _ in $(seq 100); do
  if sinfo -h -N -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then exit 0; fi
  sleep 0.2
done
echo "slurm_test_cluster: the node did not become idle (logs in $dir)" >&2
sinfo -N 2>&1 >&2 || true
exit 1
