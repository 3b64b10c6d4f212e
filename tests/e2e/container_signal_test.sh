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
# network namespace with only loopback. Before the run, a learner waiting
# for actors must exit 0 on SIGTERM and an actor looking for its learner
# must exit promptly; during the run, learner and actor get SIGTERM at once,
# as a deleted pod's containers do, and both must exit 0 well within the
# grace period, the learner having written its report and checkpoint.
# Needs root; otherwise it skips (exit 77).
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
source "$(dirname "$0")/../testing/netns_harness.sh"

netns_add "$box"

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

# state_is STATE: the learner answers the probe and reports STATE.
state_is() {
  ip netns exec "$box" "$ponder" probe --connect="$endpoint" --timeout=1s \
    "${peer_keys[@]}" 2>/dev/null | grep -q ": $1,"
}

# await_state STATE: waits up to 60 s for the learner to report STATE.
await_state() {
  for _ in $(seq 120); do
    state_is "$1" && return 0
    sleep 0.5
  done
  fail "the learner never reported state $1"
}

# stop WRAPPER...: SIGTERM to the ponder processes started by start (their
# host ids in $stop_pids), then waits up to 30 s, the actors' grace period
# in the manifests and the compose file; sets status[WRAPPER].
declare -A status
stop() {
  kill -TERM "${stop_pids[@]}"
  for wrapper in "$@"; do
    for _ in $(seq 60); do
      kill -0 "$wrapper" 2>/dev/null || break
      sleep 0.5
    done
    kill -0 "$wrapper" 2>/dev/null &&
      fail "a process still runs 30 s after SIGTERM as PID 1"
    status[$wrapper]=0
    wait "$wrapper" || status[$wrapper]=$?
  done
}

endpoint="tcp://127.0.0.1:5555"
flags=(--flagfile="$source_dir/deploy/experiment.flags" --budget=300s)
# With CURVE keys, as in a container, so that the probe may see the state.
"$ponder" keygen --out="$work/keys" --name=learner >/dev/null
"$ponder" keygen --out="$work/keys/clients" --name=actor >/dev/null
learner_keys=(--curve_key="$work/keys/learner.key"
              --authorized_keys="$work/keys/clients")
peer_keys=(--curve_key="$work/keys/clients/actor.key"
           --learner_key="$work/keys/learner.pub")

# Stopped before the run starts (`docker-compose down` or a deleted
# deployment while actors are still joining): a learner waiting for its
# actors exits 0, an actor still looking for its learner exits promptly.
start waiting-learner learner "${flags[@]}" "${learner_keys[@]}" --bind="$endpoint" --actors=1 \
  --out="$work/unstarted"
stop_pids=("$pid")
await_state waiting_for_actors
stop "${pids[-1]}"
((status[${pids[-1]}] == 0)) || fail "a learner waiting for actors exited" \
  "with status ${status[${pids[-1]}]} after SIGTERM"
start waiting-actor actor "${flags[@]}" "${peer_keys[@]}" --connect="$endpoint" \
  --connect_timeout=60s
stop_pids=("$pid")
sleep 1
stop "${pids[-1]}"
echo "stopped before the run: the learner exited 0, an actor still" \
  "connecting exited ${status[${pids[-1]}]}"

# Stopped during the run: both exit 0 and the learner writes its report.
start learner learner "${flags[@]}" "${learner_keys[@]}" --bind="$endpoint" --actors=1 \
  --out="$work/run"
stop_pids=("$pid")
learner=${pids[-1]}
start actor actor "${flags[@]}" "${peer_keys[@]}" --connect="$endpoint" --connect_timeout=60s
stop_pids+=("$pid")
actor=${pids[-1]}
await_state running
sleep 1  # into the budget, so that there is a report to write
stop "$learner" "$actor"
pids=()
((status[$learner] == 0)) ||
  fail "the learner exited with status ${status[$learner]} after SIGTERM"
((status[$actor] == 0)) ||
  fail "the actor exited with status ${status[$actor]} after SIGTERM"

for file in summary.json budget.json config.json; do
  /usr/bin/python3 -c 'import json,sys; json.load(open(sys.argv[1]))' \
    "$work/run/$file" 2>/dev/null || fail "the learner left no valid $file"
done
[[ -s $work/run/checkpoint.bin ]] || fail "the learner left no checkpoint.bin"
echo "stopped during the run: both exited 0; summary:" \
  "$(cat "$work/run/summary.json")"
echo "container_signal_test: passed"
