#!/usr/bin/env bash
# The learner and an actor stop cleanly on SIGTERM as PID 1, as in a
# container without an init process (Kubernetes' default).
#
#   container_signal_test.sh PONDER SOURCE_DIR
#
# A process that is PID 1 of its PID namespace gets no default signal
# actions: unless it handles SIGTERM, `docker stop` or a pod's deletion
# leaves it running until SIGKILL, and the learner loses its report. Here
# each process is PID 1 of its own PID namespace (unshare), both in a private
# network namespace with only loopback. Once the run is under way both get
# SIGTERM at once, as a deleted pod's containers do; both must exit 0 well
# within the grace period, and the learner must have written its report and
# checkpoint. Needs root; otherwise it skips (exit 77).
set -euo pipefail

ponder=${1:?usage: container_signal_test.sh PONDER SOURCE_DIR}
source_dir=${2:?usage: container_signal_test.sh PONDER SOURCE_DIR}

if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: container_signal_test needs root for PID and network" \
    "namespaces; run it as root (CI does)"
  exit 77
fi

box="ponder$$-box"
work=$(mktemp -d "/tmp/ponder$$.XXXXXX")
pids=()
made=0

cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  ((made)) && ip netns delete "$box" 2>/dev/null
  if ((status != 0)); then
    for log in "$work"/*.log; do
      [[ -f $log ]] && { echo "--- $(basename "$log")"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail() {
  echo "FAIL: $*"
  exit 1
}

ip netns add "$box" || fail "cannot create network namespace $box"
made=1
ip -n "$box" link set lo up

# start NAME ARGS...: ponder as PID 1 of a new PID namespace; sets $pid to
# the host's id of that process (unshare's child, the one to signal).
start() {
  local name=$1
  shift
  # --kill-child: if unshare dies, its child (our ponder) dies with it.
  ip netns exec "$box" unshare --pid --fork --kill-child "$ponder" "$@" \
    >"$work/$name.log" 2>&1 &
  pids+=($!)
  local wrapper=$!
  pid=""
  for _ in $(seq 50); do
    pid=$(pgrep -P "$wrapper" || true)
    [[ -n $pid ]] && break
    sleep 0.1
  done
  [[ -n $pid ]] || fail "$name did not start"
  [[ $(awk '/^NSpid:/ {print $NF}' "/proc/$pid/status") == 1 ]] ||
    fail "$name is not PID 1 of its namespace"
}

endpoint="tcp://127.0.0.1:5555"
flags=(--flagfile="$source_dir/deploy/experiment.flags" --budget=300s)
start learner learner "${flags[@]}" --bind="$endpoint" --actors=1 \
  --out="$work/run"
learner=$pid
learner_wrapper=${pids[-1]}
start actor actor "${flags[@]}" --connect="$endpoint" --connect_timeout=60s
actor=$pid
actor_wrapper=${pids[-1]}

# Stop only once the budget runs, so there is a report to write.
running=0
for _ in $(seq 120); do
  if ip netns exec "$box" "$ponder" probe --connect="$endpoint" \
    --timeout=1s 2>/dev/null | grep -q ": running,"; then
    running=1
    break
  fi
  sleep 0.5
done
((running)) || fail "the run never reached the running state"
sleep 1

kill -TERM "$learner" "$actor"
# The actors' grace period in the manifests and compose file is 30 s.
for _ in $(seq 60); do
  kill -0 "$learner_wrapper" 2>/dev/null ||
    kill -0 "$actor_wrapper" 2>/dev/null || break
  sleep 0.5
done
for name in learner actor; do
  wrapper_var="${name}_wrapper"
  kill -0 "${!wrapper_var}" 2>/dev/null &&
    fail "$name still running 30 s after SIGTERM as PID 1"
  status=0
  wait "${!wrapper_var}" || status=$?
  ((status == 0)) || fail "$name exited with status $status after SIGTERM"
done
pids=()

for file in summary.json budget.json config.json; do
  /usr/bin/python3 -c 'import json,sys; json.load(open(sys.argv[1]))' \
    "$work/run/$file" 2>/dev/null || fail "the learner left no valid $file"
done
[[ -s $work/run/checkpoint.bin ]] || fail "the learner left no checkpoint.bin"
echo "learner and actor stopped on SIGTERM as PID 1;" \
  "summary: $(cat "$work/run/summary.json")"
echo "container_signal_test: passed"
