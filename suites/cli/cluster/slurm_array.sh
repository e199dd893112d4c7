#!/usr/bin/env bash
# Sweeps on slurm (issue 14): starts a real single-node slurm cluster on this machine (munged,
# slurmctld and slurmd of its own, from a generated slurm.conf in a temporary folder), submits the
# four-point quarter-car sweep with `ttdyn sweep submit --slurm --now` and waits for the job array
# and the merge job. The merge must succeed, reuse all four points the array ran, and write a
# sweep.csv byte-identical to the same sweep run locally (`sweep run --jobs 1`).
# The sweeps folder's name holds a space, quotes, '#' and '%': sbatch's #SBATCH reader and slurm's
# log file name patterns must both take it as it is.
# Whatever happens, the daemons it started are stopped and its temporary folder is removed.
# Needs root (slurmd runs the jobs as their user) and Debian's slurmctld, slurmd, slurm-client and
# munge (tools/setup/install-deps.sh); without them it fails, so that CI cannot pass it unrun.
# Usage: slurm_array.sh EXE SRC
set -u
EXE=$1 SRC=$2
CASE=$SRC/suites/cli/sweep/quarter-car-sweep.toml
ID=quarter-car-sweep
WAIT_S=600  # for the jobs; the sweep's points take a few seconds each

fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "run as root: slurmd runs each job as its user"
for b in munged munge slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "$b" >/dev/null ||
    fail "$b is not installed (bash tools/setup/install-deps.sh installs slurm and munge)"
done

# A short path under /tmp: munge's socket path must fit a socket address (108 bytes).
T=$(mktemp -d /tmp/ttdyn-slurm.XXXXXX) || fail "cannot make a temporary folder"
PIDS=()   # the daemons this script started, in start order
JOBS=()   # the jobs it submitted
stop_all() {
  local rc=$? pid
  trap - EXIT INT TERM
  # Jobs first, so that no job step outlives the slurmd that started it.
  if [ ${#JOBS[@]} -gt 0 ] && [ -n "${SLURM_CONF:-}" ]; then
    scancel "${JOBS[@]}" 2>/dev/null
    for _ in $(seq 1 50); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  for ((k = ${#PIDS[@]} - 1; k >= 0; k--)); do
    pid=${PIDS[k]}
    kill "$pid" 2>/dev/null
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.2
    done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  rm -rf "$T"
  exit "$rc"
}
trap stop_all EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

show_logs() {  # what the daemons and jobs said, for a failure
  local f
  for f in "$T"/log/* "${OUT:-$T/none}/$ID"/slurm/*.log; do
    [ -f "$f" ] && { echo "--- $f (last 30 lines)"; tail -n 30 "$f"; }
  done >&2
}

# A port nothing listens on (bash's /dev/tcp connects only when something does).
free_port() {
  local p
  for _ in $(seq 1 100); do
    p=$((20000 + RANDOM % 40000))
    (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return 0; }
  done
  fail "no free port found"
}

# munge of its own, on its own socket and key, whether or not the machine runs one: nothing of the
# machine's is used or disturbed, and what it starts it can stop. munged wants the key folder
# private and the socket's folder and its parents searchable by all.
chmod 755 "$T"
mkdir -p "$T/munge-key" "$T/munge" "$T/log" "$T/state" "$T/spool" "$T/run"
chmod 700 "$T/munge-key"
if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$T/munge-key/munge.key" || fail "mungekey failed"
else
  head -c 1024 /dev/urandom >"$T/munge-key/munge.key" && chmod 400 "$T/munge-key/munge.key"
fi
SOCKET=$T/munge/munge.socket
munged --foreground --socket="$SOCKET" --key-file="$T/munge-key/munge.key" \
  --pid-file="$T/munge/munged.pid" --seed-file="$T/munge-key/munged.seed" \
  --log-file="$T/log/munged.log" >"$T/log/munged.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 1 50); do
  [ -S "$SOCKET" ] && break
  sleep 0.1
done
[ -S "$SOCKET" ] || { show_logs; fail "munged did not start"; }

HOST=$(hostname -s)
CTLD_PORT=$(free_port)
SLURMD_PORT=$(free_port)
[ "$CTLD_PORT" != "$SLURMD_PORT" ] || SLURMD_PORT=$(free_port)
export SLURM_CONF=$T/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=ttdyn-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
AuthType=auth/munge
AuthInfo=socket=$SOCKET
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
# Finished jobs stay known to scontrol for this long (no accounting database here).
MinJobAge=900
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -c -f "$SLURM_CONF" >"$T/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" >"$T/log/slurmd.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 1 300); do  # at most 60 s
  [ "$(sinfo -h -N -n "$HOST" -o %t 2>/dev/null)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -N -n "$HOST" -o %t 2>/dev/null)" = idle ] || { show_logs; fail "node $HOST not idle"; }
echo "slurm: node $HOST idle (slurmctld port $CTLD_PORT, slurmd port $SLURMD_PORT)"

SWEEPS="$T/sweeps it's \"#1\" 100%"
OUT=$SWEEPS/cluster
t0=$(date +%s)
"$EXE" sweep submit "$CASE" --slurm --now --partition test --time 10 --out "$OUT" \
  >"$T/submit.log" 2>&1
rc=$?
cat "$T/submit.log"
ARRAY=$(sed -n 's/^  array job: \([0-9][0-9]*\)$/\1/p' "$T/submit.log")
MERGE=$(sed -n 's/^  merge job: \([0-9][0-9]*\) .*/\1/p' "$T/submit.log")
[ -n "$ARRAY" ] && JOBS+=("$ARRAY")
[ -n "$MERGE" ] && JOBS+=("$MERGE")
[ "$rc" -eq 0 ] || { show_logs; fail "sweep submit: exit $rc"; }
[ -n "$ARRAY" ] && [ -n "$MERGE" ] || fail "sweep submit printed no job ids"

# state JOB: the job's state, or one per line for each task of an array.
state() { scontrol -o show job "$1" 2>/dev/null | sed -n 's/.* JobState=\([A-Z_]*\) .*/\1/p'; }
terminal='^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|PREEMPTED|BOOT_FAIL|DEADLINE)$'
for _ in $(seq 1 $((WAIT_S * 2))); do
  s=$(state "$MERGE")
  [[ "$s" =~ $terminal ]] && break
  sleep 0.5
done
echo "slurm: merge job $MERGE $s after $(($(date +%s) - t0)) s"
echo "slurm: array job $ARRAY tasks: $(state "$ARRAY" | sort | uniq -c | tr -s ' \n' ' ')"
[[ "$s" =~ $terminal ]] || { show_logs; fail "the merge job did not end within $WAIT_S s"; }
[ "$s" = COMPLETED ] || { show_logs; fail "merge job $MERGE: $s"; }
scontrol -o show job "$MERGE" | grep -q ' ExitCode=0:0 ' || { show_logs; fail "merge job: exit code"; }
[ "$(state "$ARRAY" | grep -c '^COMPLETED$')" -eq 4 ] || { show_logs; fail "not 4 completed tasks"; }
MERGE_LOG=$OUT/$ID/slurm/merge-$MERGE.log
grep -q '4 points (4 reused)' "$MERGE_LOG" || { show_logs; fail "the merge ran points itself"; }
[ "$(ls "$OUT/$ID/slurm/" | grep -c "^point-${ARRAY}_[0-3]\.log$")" -eq 4 ] ||
  { ls -la "$OUT/$ID/slurm/" >&2; fail "not one log per task"; }

echo "--- $OUT/$ID/slurm/array.sbatch"
cat "$OUT/$ID/slurm/array.sbatch"
echo "--- $OUT/$ID/slurm/merge.sbatch"
cat "$OUT/$ID/slurm/merge.sbatch"

LOCAL=$SWEEPS/local
"$EXE" sweep run "$CASE" --jobs 1 --out "$LOCAL" >"$T/local.log" 2>&1 ||
  { cat "$T/local.log" >&2; fail "local sweep run failed"; }
cmp "$OUT/$ID/sweep.csv" "$LOCAL/$ID/sweep.csv" ||
  fail "the table merged on slurm differs from the local one"
echo "sweep.csv sha256: $(sha256sum <"$OUT/$ID/sweep.csv" | cut -d' ' -f1)"
echo "slurm array sweep: ok in $(($(date +%s) - t0)) s"
