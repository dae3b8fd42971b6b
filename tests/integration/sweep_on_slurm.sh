#!/usr/bin/env bash
# A sweep through Slurm: a one-node cluster on this host (munged, slurmctld, slurmd, all from
# a temporary directory, on ports of this test's own), then a 4-run sweep (2 grid points x 2
# seeds) as a job array (`sweep --slurm --wait`), `sweep collect` again, and the same tables as
# the same sweep run locally. The daemons are stopped on every exit, and the jobs cancelled
# first so that no step outlives them. Skipped (77), saying why, where they cannot start (not
# root, Slurm or munge not installed, or a sandbox that does not let them run).
#   sweep_on_slurm.sh BIN SRC
set -euo pipefail
bin=$1
src=$2
skip() { echo "SKIP: $1"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "not root (the one-node Slurm's daemons run as root here)"
for p in munged mungekey slurmctld slurmd sbatch sinfo scancel; do
  command -v "$p" > /dev/null || skip "$p not found (apt-get install slurm-wlm munge; scripts/setup.sh does)"
done
work=$(mktemp -d)
daemons=()
cleanup() {  # never fails
  if [ -n "${SLURM_CONF:-}" ]; then scancel --quiet --full --user=root 2> /dev/null || true; sleep 1; fi
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do kill "${daemons[$i]}" 2> /dev/null || true; done
  for p in "${daemons[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$p" 2> /dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT
logs() { tail -n 20 "$work"/log/* 2> /dev/null || true; }
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/log"
chmod 755 "$work" "$work/munge"
mungekey -c -k "$work/munge/munge.key" > /dev/null 2>&1 ||
  dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 2> /dev/null
chmod 600 "$work/munge/munge.key"
munged -F -f --key-file="$work/munge/munge.key" --socket="$work/munge/munge.sock" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" > "$work/log/munged.out" 2>&1 &
daemons+=($!)
host=$(hostname -s)
port=$((RANDOM % 20000 + 30000))
cat > "$work/slurm.conf" << CONF
ClusterName=aerocosimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=aerocosim Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -D -c -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D -f "$SLURM_CONF" > "$work/log/slurmd.out" 2>&1 &
daemons+=($!)
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -o %T 2> /dev/null || true)
  [ "$state" = "idle" ] && break
  for p in "${daemons[@]}"; do kill -0 "$p" 2> /dev/null || { logs; skip "a Slurm or munge daemon could not start (above)"; }; done
  sleep 0.5
done
[ "$state" = "idle" ] || { logs; skip "the one-node Slurm did not come up (node state '$state'; logs above)"; }
echo "one-node Slurm up on $host (port $port)"

sweep=(sweep rc_on_rg_tracking --set duration_s=1 --vary "vehicle.params.d1[0]=0,0.04" --seeds 2 --no-progress)
"$bin/aerocosim" "${sweep[@]}" --jobs 2 --out "$work/local" > "$work/local.txt" || { cat "$work/local.txt"; exit 1; }
# A sweep directory with a space in its path: the job script quotes every path.
sweep_dir="$work/with space/slurm"
mkdir -p "$work/with space"
"$bin/aerocosim" "${sweep[@]}" --slurm --wait --out "$sweep_dir" > "$work/slurm.txt" ||
  { cat "$work/slurm.txt"; logs; exit 1; }
cat "$work/slurm.txt"
grep -q "^#SBATCH --array=0-3$" "$sweep_dir/slurm/sweep.sbatch"
for i in 0 1 2 3; do
  [ -s "$sweep_dir/slurm/task-$i.out" ] || { echo "task $i left no output: it did not run through Slurm"; exit 1; }
done
# The tables again from the results alone, as after a submission without --wait.
rm "$sweep_dir/sweep.csv" "$sweep_dir/aggregate.csv"
"$bin/aerocosim" sweep collect "$sweep_dir" > /dev/null
diff "$work/local/sweep.csv" "$sweep_dir/sweep.csv"
diff "$work/local/aggregate.csv" "$sweep_dir/aggregate.csv"
[ "$(grep -c ',stable,' "$sweep_dir/sweep.csv")" -eq 4 ] || { cat "$sweep_dir/sweep.csv"; exit 1; }
echo "Slurm sweep: 4 tasks, the same sweep.csv and aggregate.csv as the local sweep"
