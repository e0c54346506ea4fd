#!/usr/bin/env bash
# The Slurm engine for real: installs Debian's slurm-wlm and munge if missing, starts a
# one-node cluster on this machine (munged, slurmctld, slurmd; no cgroups, no accounting) from a
# configuration of its own in a temporary directory, submits tests/sweeps/small.yaml as a job array
# with `hexswarm sweep --engine slurm`, and checks that its runs.csv and table.csv are the local
# engine's, byte for byte. The daemons are stopped and the directory removed on every exit.
# Usage: tests/slurm/run.sh [HEXSWARM_BINARY]   (default: build/hexswarm)
set -euo pipefail
cd "$(dirname "$0")/../.."
hexswarm=$(realpath "${1:-build/hexswarm}")

need=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if ((${#need[@]})); then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  echo "slurm test: installing ${need[*]}" >&2
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${need[@]}" >/dev/null
fi

tmp=$(mktemp -d /tmp/hexswarm-slurm.XXXXXX)
chmod 700 "$tmp"
node=$(hostname -s)
user=$(id -un)
stop() {
  set +e
  SLURM_CONF="$tmp/slurm.conf" scontrol shutdown >/dev/null 2>&1
  for pidfile in slurmd.pid slurmctld.pid munged.pid; do
    [[ -f "$tmp/$pidfile" ]] && kill "$(cat "$tmp/$pidfile")" 2>/dev/null
  done
  sleep 1
  rm -rf "$tmp"
}
trap stop EXIT

# munge: a key and a socket of this test's own, so that a munged already running is left alone.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 700 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key"
munged --force --socket="$tmp/munge/munge.socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/munge.seed"

cpus=$(nproc)
cat >"$tmp/slurm.conf" <<CONF
ClusterName=hexswarm-test
SlurmctldHost=$node
SlurmUser=$user
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket
SlurmctldPort=16917
SlurmdPort=16918
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
ReturnToService=2
MpiDefault=none
NodeName=$node CPUs=$cpus RealMemory=4000 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 30); do
  sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 1
done
if ! sinfo -h -o '%T' | grep -qE '^(idle|mixed|allocated)'; then
  echo "slurm test: the node did not come up:" >&2
  sinfo >&2 || true
  tail -n 20 "$tmp"/slurmctld.log "$tmp"/slurmd.log >&2 || true
  exit 1
fi
echo "slurm test: one-node cluster up ($node, $cpus CPUs)"

"$hexswarm" sweep tests/sweeps/small.yaml --out "$tmp/local" >/dev/null 2>&1
# Chunks of 5 jobs: 24 jobs in 5 array tasks, at most 2 at once.
"$hexswarm" sweep tests/sweeps/small.yaml --engine slurm --chunk 5 --max-running 2 --time 00:10:00 \
  --out "$tmp/slurm"
grep -q -- '--array=0-4%2' "$tmp/slurm/slurm/sweep.sbatch"
cmp "$tmp/local/runs.csv" "$tmp/slurm/runs.csv"
cmp "$tmp/local/table.csv" "$tmp/slurm/table.csv"
echo "slurm test: passed: the job array's runs.csv and table.csv are the local engine's"
