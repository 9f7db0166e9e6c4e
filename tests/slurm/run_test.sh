#!/usr/bin/env bash
# `fdcmac slurm` on a real Slurm (docs/cluster.md): starts a private single-node Slurm (munged,
# slurmctld, slurmd from Debian's packages, as root, in the foreground, no systemd, a minimal
# slurm.conf in a temporary directory, free ports), then
#   1. submits a sweep of 8 runs as a 4-task job array plus its merge job, waits, and checks that
#      sweep.csv is byte-identical to a one-process `fdcmac run` and that each shard's provenance
#      records its job, array-job and array-task ids;
#   2. submits it again held, cancels task 3, releases the rest: the merge job (afterany) runs,
#      refuses (the runs of shard 3 are missing) and writes no sweep.csv; resubmitting task 3 with
#      `fdcmac slurm ... --tasks 3` runs shard 3 of the same 4 and a new merge writes sweep.csv,
#      byte-identical again;
# and stops every job and daemon it started, by PID, and checks that none is left.
#
#   tests/slurm/run_test.sh FDCMAC_PROGRAM
#
# Needs root (the daemons run as root) and the packages slurmctld, slurmd, slurm-client and munge
# (scripts/setup installs them). Where it cannot run it says why and exits 1, or 0 when
# FDCMAC_SKIP_SLURM_TEST=1 (a machine where Slurm cannot be started: the skip is then explicit).
# About 15 s on an idle 2-core machine.
set -euo pipefail

fdcmac=${1:?usage: tests/slurm/run_test.sh FDCMAC_PROGRAM}
fdcmac=$(cd "$(dirname "$fdcmac")" && pwd)/$(basename "$fdcmac")
here=$(cd "$(dirname "$0")" && pwd)

cannot_run() {
  if [ "${FDCMAC_SKIP_SLURM_TEST:-}" = 1 ]; then
    echo "slurm test: SKIPPED (FDCMAC_SKIP_SLURM_TEST=1): $1"
    exit 0
  fi
  echo "slurm test: cannot run: $1 (set FDCMAC_SKIP_SLURM_TEST=1 to skip it explicitly)" >&2
  exit 1
}
[ "$(id -u)" -eq 0 ] || cannot_run "not root (munged, slurmctld and slurmd run as root here)"
for program in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo python3; do
  command -v "$program" >/dev/null 2>&1 || cannot_run "$program not found (scripts/setup installs slurmctld slurmd slurm-client munge)"
done
[ -x "$fdcmac" ] || cannot_run "$fdcmac is not an executable"

t0=$(date +%s.%N)
elapsed() { awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }
say() { echo "slurm test [$(elapsed) s]: $*"; }
fail() {
  echo "slurm test: FAILED: $*" >&2
  exit 1
}

tmp=$(mktemp -d /tmp/fdcmac-slurm-test.XXXXXX)
chmod 755 "$tmp"
pids=()  # the daemons, in start order
jobs_submitted=()

# Stops what this test started: the jobs first (their processes outlive a stopped slurmd), then
# the daemons in reverse order, each by its PID; then checks that none of them, and no process
# of a job (each names a file under $tmp), is left.
cleanup() {
  local status=$? left pid
  set +e
  if ((${#jobs_submitted[@]})) && [ -n "${SLURM_CONF:-}" ]; then
    scancel "${jobs_submitted[@]}" 2>/dev/null
    for _ in $(seq 1 100); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[i]}
    kill "$pid" 2>/dev/null
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
      echo "slurm test: daemon $pid did not stop on SIGTERM; killing it" >&2
      kill -9 "$pid" 2>/dev/null
      status=1
    fi
    wait "$pid" 2>/dev/null
  done
  left=$(pgrep -f -- "$tmp" || true)
  if [ -n "$left" ]; then
    echo "slurm test: FAILED: processes left running after the test: $(ps -o pid=,args= -p "${left//$'\n'/,}")" >&2
    kill -9 $left 2>/dev/null
    status=1
  fi
  if ((status != 0)); then
    for log in "$tmp"/*.log "$tmp"/out*/*.slurm/*.log; do
      [ -f "$log" ] && { echo "== $log"; tail -20 "$log"; } >&2
    done
  else
    echo "slurm test: every job and daemon stopped, none left; passed in $(elapsed) s"
  fi
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT

# Two free TCP ports, distinct (both sockets are open when the ports are read).
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')

# munge: a fresh key, its own socket.
mkdir -m 755 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --foreground --socket="$tmp/munge/munge.socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/munged.seed" >/dev/null 2>&1 &
pids+=($!)

cpus=$(nproc)
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<EOF
ClusterName=fdcmactest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
MailProg=/bin/true
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SchedulerParameters=batch_sched_delay=0,sched_interval=1
MinJobAge=5
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"
for _ in $(seq 1 100); do
  [ -S "$tmp/munge/munge.socket" ] && break
  sleep 0.05
done
[ -S "$tmp/munge/munge.socket" ] || fail "munged did not start"
# In the foreground each daemon also copies its log file to stderr: the log files are enough.
slurmctld -D -c -f "$SLURM_CONF" >/dev/null 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 1 200); do
  [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] && break
  sleep 0.1
done
[ "$(sinfo -h -o %t 2>/dev/null)" = idle ] || fail "the node did not become idle: $(sinfo 2>&1)"
say "single-node Slurm up (munged, slurmctld, slurmd: PIDs ${pids[*]}), $cpus CPUs"

# Waits until no job is pending, running or completing.
wait_for_queue() {
  for _ in $(seq 1 600); do
    [ -z "$(squeue -h -t PD,R,CG,CF -o %i)" ] && return 0
    sleep 0.1
  done
  fail "jobs still queued after 60 s: $(squeue)"
}
# The job ids of `fdcmac slurm`'s two lines: "<name>: array job ID: ..." and "<name>: merge job ID: ...".
job_id() { sed -n "s/^[^:]*: $1 job \\([0-9]*\\):.*/\\1/p" "$2"; }

config="$here/sweep.yaml"
cd "$tmp"
"$fdcmac" run "$config" --out ref -q -j 1
say "reference: one process"

# 1. The whole sweep as a 4-task array and its merge job.
"$fdcmac" slurm "$config" --shards 4 --out out >submit.txt
cat submit.txt
array=$(job_id array submit.txt)
merge=$(job_id merge submit.txt)
[ -n "$array" ] && [ -n "$merge" ] || fail "no job ids printed"
jobs_submitted+=("$array" "$merge")
wait_for_queue
cmp ref/slurm_sweep/sweep.csv out/slurm_sweep/sweep.csv || fail "sweep.csv of the array differs from one process's"
say "array $array + merge $merge: sweep.csv byte-identical to one process's"
python3 - "$array" out/slurm_sweep <<'EOF' || fail "provenance does not record the job ids"
import json, sys
array, sweep = sys.argv[1], sys.argv[2]
for k in range(1, 5):
    s = json.load(open(f"{sweep}/provenance-shard-{k}-of-4.json"))["scheduler"]
    assert s["name"] == "slurm" and s["array_job_id"] == array and s["array_task_id"] == str(k), s
    assert s["job_id"].isdigit(), s
print("slurm test: provenance of shards 1-4: array job", array, "tasks 1-4")
EOF

# 2. Task 3 cancelled, the merge refuses, task 3 resubmitted alone, merged again.
"$fdcmac" slurm "$config" --shards 4 --out out2 -- --hold >submit2.txt
array=$(job_id array submit2.txt)
merge=$(job_id merge submit2.txt)
jobs_submitted+=("$array" "$merge")
scancel "${array}_3"
scontrol release "$array" "$merge"
wait_for_queue
[ ! -e out2/slurm_sweep/sweep.csv ] || fail "merge wrote sweep.csv with shard 3 cancelled"
merge_log=out2/slurm_sweep.slurm/merge-$merge.log
grep -q "runs have no completed summary" "$merge_log" || fail "the merge log does not name the missing runs: $(cat "$merge_log")"
say "task ${array}_3 cancelled: merge $merge refused (the missing runs named in its log), no sweep.csv"
"$fdcmac" slurm "$config" --shards 4 --out out2 --tasks 3 >submit3.txt
cat submit3.txt
array3=$(job_id array submit3.txt)
merge3=$(job_id merge submit3.txt)
jobs_submitted+=("$array3" "$merge3")
wait_for_queue
cmp ref/slurm_sweep/sweep.csv out2/slurm_sweep/sweep.csv || fail "sweep.csv after resubmitting task 3 differs"
python3 - "$array3" out2/slurm_sweep <<'EOF' || fail "provenance of the resubmitted task"
import json, sys
s = json.load(open(f"{sys.argv[2]}/provenance-shard-3-of-4.json"))["scheduler"]
assert s["array_job_id"] == sys.argv[1] and s["array_task_id"] == "3", s
EOF
say "task 3 resubmitted (array $array3, shard 3 of 4) and merged ($merge3): sweep.csv byte-identical"
