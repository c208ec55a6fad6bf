#!/usr/bin/env bash
# Integration test: a real single-node Slurm cluster (slurmctld, slurmd,
# munge) runs a small sweep as a job array through scripts/slurm/submit.sh;
# the merged summary must equal a single-process run. Starts and stops
# exactly the daemons it needs; exits 77 (skipped) where it cannot run.
set -euo pipefail
limbmpc=$1; source_dir=$2
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to start munge and slurm daemons"
for b in slurmctld slurmd sbatch sinfo munged mungekey; do
  command -v "$b" >/dev/null || [ -x "/usr/sbin/$b" ] || skip "$b is not installed (Debian slurmctld slurmd slurm-client munge)"
done
pgrep -x slurmctld >/dev/null && skip "a slurmctld is already running here; not touching it"

T=$(mktemp -d); H=$(hostname -s); N=$(nproc)
started=()
conf=/etc/slurm/slurm.conf
backup=""
cleanup() {
  for p in "${started[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${started[@]}"; do wait "$p" 2>/dev/null || true; done
  if [ -n "$backup" ]; then mv "$backup" "$conf"; else rm -f "$conf"; fi
  rm -rf "$T"
}
trap cleanup EXIT
mkdir -p "$T/state" "$T/spool" "$T/log" /etc/slurm
[ -f "$conf" ] && { backup="$T/slurm.conf.orig"; cp "$conf" "$backup"; }
[ -s /etc/munge/munge.key ] || mungekey --create --keyfile=/etc/munge/munge.key
chown munge:munge /etc/munge/munge.key; chmod 0400 /etc/munge/munge.key
mkdir -p /run/munge; chown munge:munge /run/munge; chmod 0755 /run/munge
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
cat > "$conf" <<CONF
ClusterName=limbmpc-ci
SlurmctldHost=$H
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerParameters=batch_sched_delay=0
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
NodeName=$H CPUs=$N RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
if ! [ -S /run/munge/munge.socket.2 ] || ! pgrep -x munged >/dev/null; then
  setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged --foreground --force >"$T/log/munged.out" 2>&1 &
  started+=($!)
  for _ in $(seq 50); do [ -S /run/munge/munge.socket.2 ] && break; sleep 0.1; done
fi
/usr/sbin/slurmctld -D >"$T/log/slurmctld.out" 2>&1 & started+=($!)
/usr/sbin/slurmd -D >"$T/log/slurmd.out" 2>&1 & started+=($!)
for _ in $(seq 600); do [ "$(sinfo -h -N -o %t 2>/dev/null)" = idle ] && break; sleep 0.1; done
[ "$(sinfo -h -N -o %t)" = idle ] || { cat "$T/log/"*; echo "FAILED: the node never became idle"; exit 1; }

config="$source_dir/configs/smoke_sweep.yaml"
report=$(LIMBMPC="$limbmpc" SBATCH_OPTIONS="--cpus-per-task=1" "$source_dir/scripts/slurm/submit.sh" 3 "$config" "$T/run")
for _ in $(seq 1800); do
  squeue -h -j "$report" 2>/dev/null | grep -q . || break
  sleep 0.2
done
[ -f "$T/run/summary.csv" ] || { cat "$T/run/"slurm-*.out "$T/log/slurmctld.log" 2>/dev/null | tail -40; echo "FAILED: no merged summary"; exit 1; }
"$limbmpc" run "$config" --jobs 2 --out "$T/single" 2>/dev/null
for f in summary.csv table.csv table.md; do
  cmp "$T/run/$f" "$T/single/$f" || { echo "FAILED: $f differs between the Slurm array and one process"; exit 1; }
done
echo "PASSED: 3-task job array + dependent report job == single-process run ($(($(wc -l < "$T/run/summary.csv") - 1)) trials)"
