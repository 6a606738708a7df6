#!/usr/bin/env bash
# The README's farm recipes, run as printed: starts a single-node Slurm (munged, slurmctld, slurmd, with a
# generated slurm.conf) under OUT, installs airbrush into a prefix there (cmake --install BUILD_DIR) and puts it
# on the PATH as the README says, then runs the README's sbatch line and its GNU parallel line verbatim over a
# 24-frame batch in farm/jobs.jsonl, and checks that every frame exists and is byte-identical to the same
# turntable rendered by one `airbrush render` process. Stops every daemon it started, by the process ids it
# started.
#
#   slurm_farm_test.sh AIRBRUSH SOURCE_DIR OUT BUILD_DIR
# Exit 0 on success, 77 (skipped) when Slurm or munge is not installed, anything else on failure.
set -euo pipefail

airbrush=$(realpath "$1")
src=$(realpath "$2")
out=$3
build=$(realpath "$4")
frames=24 size=96x120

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

# The README's recipes, as printed (the sbatch line and the GNU parallel line, taken from README.md), run in a
# folder that holds farm/jobs.jsonl and the repository's scripts/, with the installed airbrush on the PATH.
readme_line() { grep -m1 -E "$1" "$src/README.md" || fail "README.md has no line matching $1"; }
sbatch_line=$(readme_line '^JOBS=.* sbatch --array=')
parallel_line=$(readme_line '^parallel .* airbrush batch ')
cmake --install "$build" --prefix "$out/prefix" >"$out/log/install.log" || fail "cmake --install failed"
export PATH="$out/prefix/bin:$PATH"
unset AIRBRUSH
ln -s "$src/scripts" "$out/work/scripts"
tasks=$(echo "$sbatch_line" | grep -o -- '--array=0-[0-9]*' | grep -o '[0-9]*$')
tasks=$((tasks + 1))

# The batch: the demo head's 24-frame turntable in jobs of 3 frames.
mkdir -p "$out/work/farm"
jobs=$out/work/farm/jobs.jsonl
: >"$jobs"
for ((first = 0; first < frames; first += 3)); do
  printf '{"mesh": "builtin:head", "size": "%s", "turntable": %d, "frames": "%d:%d", "out": "frames/head.png"}\n' \
    "$size" "$frames" "$first" $((first + 2)) >>"$jobs"
done
njobs=$((frames / 3))

submitted=$(cd "$out/work" && bash -c "$sbatch_line") || fail "the README's sbatch line failed: $sbatch_line"
job=$(echo "$submitted" | grep -o '[0-9]*$')
[ -n "$job" ] || fail "sbatch said '$submitted', not the job's id"
# Wait for every task to end (sbatch --wait polls in steps of up to 30 s; this asks twice a second).
states=""
for _ in $(seq 600); do
  states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c | tr -s ' ' || true)
  # Done when no task is still to run and every task has a record (under load slurmctld may list an array's
  # last task a moment after the others have ended).
  ended=$(scontrol -o show job "$job" | grep -cE 'JobState=(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY)' || true)
  echo "$states" | grep -qE 'PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED' || [ "$ended" -lt "$tasks" ] || break
  sleep 0.5
done
[ "$(scontrol -o show job "$job" | grep -c 'JobState=COMPLETED')" -eq "$tasks" ] ||
  fail "the array's tasks did not all complete: $states"
[ "$(scontrol -o show job "$job" | grep -c 'ExitCode=0:0')" -eq "$tasks" ] || fail "a task exited with an error"
echo "array job $job ($tasks tasks) done in $(($(date +%s) - started)) s"

# The same frames from one process, rendered the plain way.
"$airbrush" render builtin:head --size "$size" --turntable "$frames" -o "$out/ref/head.png" 2>/dev/null

for ((i = 0; i < frames; i++)); do
  name=$(printf 'head_%04d.png' "$i")
  [ -f "$out/work/farm/frames/$name" ] || fail "frame $name is missing"
  cmp -s "$out/work/farm/frames/$name" "$out/ref/$name" || fail "frame $name differs from the single-process run"
done
for ((k = 0; k < tasks; k++)); do
  mine=$(( (njobs - k + tasks - 1) / tasks ))  # jobs k, k + tasks, ...
  ((mine >= 0)) || mine=0
  log=$(ls "$out/work"/airbrush-"$job"_"$k".log 2>/dev/null) || fail "task $k left no log"
  grep -q "shard $k/$tasks: $mine jobs, $mine done, 0 skipped, 0 failed" "$log" ||
    fail "task $k did not run shard $k/$tasks's $mine jobs: $(tail -1 "$log")"
done

# The README's GNU parallel line over the same jobs file, with the first job's frames gone: it renders that job
# again and skips the others (--skip-existing), and the frames are the same.
if command -v parallel >/dev/null; then
  rm "$out/work/farm/frames"/head_000[0-2].png
  (cd "$out/work" && bash -c "$parallel_line") 2>"$out/log/parallel.log" || fail "the README's parallel line failed"
  [ "$(grep -c ' done, ' "$out/log/parallel.log")" -ge 1 ] || fail "parallel ran no shard: $(tail -2 "$out/log/parallel.log")"
  for ((i = 0; i < frames; i++)); do
    name=$(printf 'head_%04d.png' "$i")
    cmp -s "$out/work/farm/frames/$name" "$out/ref/$name" || fail "GNU parallel's frame $name differs"
  done
  echo "GNU parallel: the same $frames frames"
fi
echo "PASS: $frames frames from a $tasks-task Slurm array equal the single-process run ($(($(date +%s) - started)) s)"
