#!/usr/bin/env bash
# The Slurm path tested for real on this machine: a private single-node Slurm (Debian's
# slurm-wlm and munge), the suite submitted as a 2-task job array plus the afterok merge step
# (submit.sh), a bounded wait, and the merged report compared byte for byte (but the measured
# CPU seconds per plan) with the same suite
# run locally without Slurm.
#   tools/cluster/local_slurm_test.sh [SUITE] [TIMEOUT_SECONDS]     (default: smoke, 1800)
# Needs root (munged, slurmd). Starts its own slurmctld and slurmd on private ports with a
# private slurm.conf (SLURM_CONF) and stops them, and munged if it started it, on exit.
# Not part of tools/test.sh: the smoke suite runs twice (local and on Slurm), minutes each.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
suite=${1:-smoke}
timeout=${2:-1800}
bin=${ROPRAS3:-$here/build/bin/ropras3}
[ -x "$bin" ] || { echo "local_slurm_test: build first ($bin missing)" >&2; exit 1; }
[ "$(id -u)" = 0 ] || { echo "local_slurm_test: needs root (munged, slurmd)" >&2; exit 1; }

# The packages (tools/setup.sh --cluster installs them too).
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge
fi

work=$(mktemp -d /tmp/ropras3-slurm.XXXXXX)
pids=()
cleanup() {
  local stop=("${pids[@]}")
  for f in "$work/slurmctld.pid" "$work/slurmd.pid"; do [ -f "$f" ] && stop+=("$(cat "$f")"); done
  [ -n "${munged_pid:-}" ] && stop+=("$munged_pid")
  for p in "${stop[@]}"; do kill "$p" 2>/dev/null || true; done
  # Wait for them to go (slurmctld writes its state as it stops), at most 10 s.
  for _ in $(seq 50); do
    alive=0
    for p in "${stop[@]}"; do [ -d "/proc/$p" ] && ! grep -q '^State:.*Z' "/proc/$p/status" 2>/dev/null && alive=1; done
    ((alive)) || break
    sleep 0.2
  done
}
trap cleanup EXIT

# munge: a key and a running munged (reused when one runs already).
mkdir -p /run/munge /var/log/munge /var/lib/munge /etc/munge
if ! munge -n >/dev/null 2>&1; then
  [ -s /etc/munge/munge.key ] || { mungekey --create --keyfile=/etc/munge/munge.key 2>/dev/null ||
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none; }
  chmod 400 /etc/munge/munge.key
  munged --force --pid-file="$work/munged.pid"
  for _ in $(seq 50); do munge -n >/dev/null 2>&1 && break; sleep 0.1; done
  munged_pid=$(cat "$work/munged.pid")
fi

host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=ropras3test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld
slurmd
for _ in $(seq 100); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || { echo "local_slurm_test: node not idle ($state); logs in $work" >&2; trap - EXIT; cleanup; exit 1; }
echo "local_slurm_test: slurm up ($host, $cpus CPUs) in $work"

start=$(date +%s)
read -r array merge < <(ROPRAS3=$bin "$here/tools/cluster/submit.sh" "$suite" "$work/cluster" 2 $((cpus / 2 > 0 ? cpus / 2 : 1)))
echo "local_slurm_test: submitted array $array, merge $merge"
# Meanwhile the same suite without Slurm, for the comparison (it shares the cores).
"$bin" bench --suite "$suite" --out "$work/local" --quiet > /dev/null 2> "$work/local.log"
"$bin" report "$work"/local/*.jsonl --against rop > "$work/local.md"
# Bounded wait: a failed task would leave the afterok merge pending for ever.
while squeue -h -j "$array,$merge" 2>/dev/null | grep -q .; do
  if (( $(date +%s) - start > timeout )); then
    squeue -j "$array,$merge" || true
    scancel "$array" "$merge" || true
    echo "local_slurm_test: FAIL: jobs still queued after ${timeout}s; logs in $work" >&2
    trap - EXIT; cleanup; exit 1
  fi
  sleep 2
done
[ -s "$work/cluster/report.md" ] || { echo "local_slurm_test: FAIL: no merged report (task failed?): $(cat "$work"/cluster/*.out 2>/dev/null | tail -20)" >&2; exit 1; }
# The report without its one measured column (ms/plan, the 15th field of a table row).
untimed() { awk 'BEGIN { FS = OFS = "|" } NF == 18 { $15 = " " } { print }' "$1"; }
if ! cmp <(untimed "$work/local.md") <(untimed "$work/cluster/report.md"); then
  diff "$work/local.md" "$work/cluster/report.md" || true
  echo "local_slurm_test: FAIL: merged report differs from the local one" >&2
  exit 1
fi
echo "local_slurm_test: ok: merged report of the 2-task array equals the local run's ($(( $(date +%s) - start )) s)"
if [ -n "${KEEP:-}" ]; then cp -r "$work/cluster" "$KEEP"; echo "kept in $KEEP"; fi
trap - EXIT
cleanup
rm -rf "$work"
