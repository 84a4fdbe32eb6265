#!/usr/bin/env bash
# The benchmark workflow scales out on Slurm (issue 16): a one-node Slurm
# cluster on localhost (munged, slurmctld, slurmd; no cgroups, no
# accounting) inside this test's temporary folder, the quick set through
# `scripts/bench quick --slurm` (one job per explore run), and the same set
# run locally: both results.csv agree in every deterministic column. The
# test stops exactly the three daemons it started (by their PIDs) and
# skips (exit 77, with the reason) only when a Slurm or munge program is
# missing. Ports 6817/6818 must be free. Recipe: docs/slurm-local.md.
source "$TS_LIB_SH"
for p in munged mungekey slurmctld slurmd sinfo sbatch squeue scontrol snakemake; do
  command -v "$p" >/dev/null ||
    { echo "SKIP: $p is not installed (scripts/setup installs slurm-wlm, munge, snakemake)"; exit 77; }
done
export TS_BIN
T="$WORK/slurm"
pids=()
stop_daemons() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null; done
  pids=()
}
trap stop_daemons EXIT

mkdir -p "$T"/{munge,etc,spool/ctld,spool/d,log,run}
chmod 755 "$T/munge"
mungekey --create --keyfile="$T/munge/munge.key" || fail "mungekey"
chmod 600 "$T/munge/munge.key"
munged -F --force --socket="$T/munge/munge.socket" \
  --key-file="$T/munge/munge.key" --pid-file="$T/run/munged.pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/munge/munged.seed" &
pids+=($!)
for _ in $(seq 100); do [ -S "$T/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$T/munge/munge.socket" ] || { fail "munged did not start"; finish; }

cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
cat >"$T/etc/slurm.conf" <<CONF
ClusterName=tstest
SlurmctldHost=localhost
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$T/spool/ctld
SlurmdSpoolDir=$T/spool/d
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/etc/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" >"$T/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >"$T/log/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 150); do
  state=$(sinfo -h -N -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
if [ "$state" != idle ]; then
  fail "the node did not come up (sinfo: '$state'); logs in $T/log"
  tail -5 "$T"/log/*.log >&2
  finish
fi

# The quick set through Slurm, then locally.
TS_BENCH_OUT="$WORK/via_slurm" "$TS_SOURCE/scripts/bench" quick --slurm -j 4 \
  >"$WORK/slurm.log" 2>&1 || { tail -30 "$WORK/slurm.log"; fail "scripts/bench quick --slurm"; }
grep -q "Submitted batch job\|slurm jobid\|Job .* has been submitted" "$WORK/slurm.log" ||
  fail "no job went through Slurm"
TS_BENCH_OUT="$WORK/local" "$TS_SOURCE/scripts/bench" quick \
  >"$WORK/local.log" 2>&1 || { tail -30 "$WORK/local.log"; fail "scripts/bench quick"; }
/usr/bin/python3 "$TS_SOURCE/tests/workflow/check_results.py" \
  "$WORK/via_slurm" "$WORK/local" || fail "results"

stop_daemons
for f in "$T/run/slurmctld.pid" "$T/run/slurmd.pid"; do
  [ -f "$f" ] && kill -0 "$(cat "$f")" 2>/dev/null && fail "$f still running"
done
finish
