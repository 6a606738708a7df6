#!/usr/bin/env bash
# The Slurm recipe on a real cluster: starts a single-node Slurm (munged, slurmctld, slurmd, with a generated
# slurm.conf) under OUT, submits scripts/farm/airbrush-array.sbatch as a 4-task array over a 24-frame batch,
# waits for it, and checks that every frame exists and is byte-identical to the same turntable rendered by
# one `airbrush render` process. Stops every daemon it started, by the process ids it started.
#
#   slurm_farm_test.sh AIRBRUSH SOURCE_DIR OUT
# Exit 0 on success, 77 (skipped) when Slurm or munge is not installed, anything else on failure.
set -euo pipefail

airbrush=$(realpath "$1")
src=$(realpath "$2")
out=$3
frames=24 tasks=4 size=96x120

for tool in munged slurmctld slurmd sbatch sinfo; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool is not installed (scripts/setup installs slurm-wlm and munge)"
    exit 77
  fi
done

rm -rf "$out"
mkdir -p "$out"/{state,spool,log,work,ref}
out=$(realpath "$out")
started=$(date +%s)

pids=()
stop_daemons() {
  local pid i
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[i]}
    kill -TERM "$pid" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  [ -n "${sock_dir:-}" ] && rm -rf "$sock_dir"
  return 0
}
fail() {
  echo "FAIL: $*" >&2
  for f in "$out"/log/*.log; do
    [ -f "$f" ] && { echo "--- $f" >&2; tail -n 20 "$f" >&2; }
  done
  exit 1
}
trap stop_daemons EXIT

# A free TCP port pair on loopback, for slurmctld and slurmd.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
for _ in $(seq 50); do
  port=$((20000 + RANDOM % 20000))
  port_free "$port" && port_free $((port + 1)) && break
done

# munge: a fresh key, its socket in OUT (or a short folder in /tmp when OUT's path is too long for a socket).
sock_dir=""
if ((${#out} > 80)); then
  sock_dir=$(mktemp -d /tmp/airbrush-munge.XXXXXX)
  socket=$sock_dir/munge.socket
else
  socket=$out/munge.socket
fi
head -c 1024 /dev/urandom >"$out/munge.key"
chmod 0400 "$out/munge.key"
munged --foreground --force --key-file="$out/munge.key" --socket="$socket" --pid-file="$out/munged.pid" \
  --log-file="$out/log/munged.log" --seed-file="$out/munged.seed" >"$out/log/munged.out" 2>&1 &
pids+=($!)

node=$(hostname -s)
user=$(id -un)
conf=$out/slurm.conf
cat >"$conf" <<EOF
ClusterName=airbrushtest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$out/state
SlurmdSpoolDir=$out/spool
SlurmctldPidFile=$out/slurmctld.pid
SlurmdPidFile=$out/slurmd.pid
SlurmctldLogFile=$out/log/slurmctld.log
SlurmdLogFile=$out/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=farm Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$conf

for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not start"
slurmctld -D -i -f "$conf" >"$out/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$conf" -N "$node" >"$out/log/slurmd.out" 2>&1 &
pids+=($!)

state=""
for _ in $(seq 120); do
  state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "the node is not idle after 60 s (state '$state')"
echo "slurm up in $(($(date +%s) - started)) s (ports $port, $((port + 1)))"

# The batch: the demo head's 24-frame turntable in jobs of 3 frames, so each of the 4 tasks takes two jobs.
jobs=$out/work/jobs.jsonl
: >"$jobs"
for ((first = 0; first < frames; first += 3)); do
  printf '{"mesh": "builtin:head", "size": "%s", "turntable": %d, "frames": "%d:%d", "out": "frames/head.png"}\n' \
    "$size" "$frames" "$first" $((first + 2)) >>"$jobs"
done

job=$(sbatch --parsable --array=0-$((tasks - 1)) --chdir="$out/work" --output="$out/log/task-%a.log" \
  --export=ALL,JOBS="$jobs",AIRBRUSH="$airbrush" "$src/scripts/farm/airbrush-array.sbatch") ||
  fail "sbatch refused the array"
job=${job%%;*}
# Wait for every task to end (sbatch --wait polls in steps of up to 30 s; this asks twice a second).
states=""
for _ in $(seq 600); do
  states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c | tr -s ' ' || true)
  echo "$states" | grep -qE 'PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED' || break
  sleep 0.5
done
[ "$(scontrol -o show job "$job" | grep -c 'JobState=COMPLETED')" -eq "$tasks" ] ||
  fail "the array's tasks did not all complete: $states"
[ "$(scontrol -o show job "$job" | grep -c 'ExitCode=0:0')" -eq "$tasks" ] || fail "a task exited with an error"
echo "array job $job done in $(($(date +%s) - started)) s"

# The same frames from one process, rendered the plain way.
"$airbrush" render builtin:head --size "$size" --turntable "$frames" -o "$out/ref/head.png" 2>/dev/null

for ((i = 0; i < frames; i++)); do
  name=$(printf 'head_%04d.png' "$i")
  [ -f "$out/work/frames/$name" ] || fail "frame $name is missing"
  cmp -s "$out/work/frames/$name" "$out/ref/$name" || fail "frame $name differs from the single-process run"
done
for ((k = 0; k < tasks; k++)); do
  grep -q "shard $k/$tasks: 2 jobs, 2 done, 0 skipped, 0 failed" "$out/log/task-$k.log" ||
    fail "task $k did not run shard $k/$tasks's two jobs"
done

# The README's GNU parallel one-liner over the same jobs gives the same frames.
if command -v parallel >/dev/null; then
  mkdir -p "$out/parallel"
  sed 's#"frames/head.png"#"parallel/head.png"#' "$jobs" >"$out/work/jobs_parallel.jsonl"
  parallel -j 2 "$airbrush" batch "$out/work/jobs_parallel.jsonl" --shard {}/4 --skip-existing ::: 0 1 2 3 \
    2>"$out/log/parallel.log" || fail "the GNU parallel run failed"
  for ((i = 0; i < frames; i++)); do
    name=$(printf 'head_%04d.png' "$i")
    cmp -s "$out/work/parallel/$name" "$out/ref/$name" || fail "GNU parallel's frame $name differs"
  done
  echo "GNU parallel: the same $frames frames"
fi
echo "PASS: $frames frames from a $tasks-task Slurm array equal the single-process run ($(($(date +%s) - started)) s)"
