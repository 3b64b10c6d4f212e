#!/usr/bin/env bash
# The learner and two actors on three network hosts, as in a cluster.
#
#   multihost_test.sh PONDER SOURCE_DIR
#
# Each process runs in its own network namespace; the hosts meet on a bridge
# inside a fourth "switch" namespace and talk over 10.231.0.0/24, a subnet
# that exists only between these namespaces (nothing is added to the root
# namespace, so no traffic can leave them). The experiment uses the
# deployment's own flagfile with a budget of a few seconds. One actor starts
# before the learner (it must wait and retry), the other after the learner
# answers `ponder probe` across the network. The learner binds all
# interfaces, so it runs with CURVE keys (`ponder keygen`), and a probe
# without keys gets no answer. A `ponder run` on loopback with
# the same settings is the reference its results are compared with
# (tests/e2e/run_shape.py). Every namespace is removed on exit, failed or
# not. Needs root; otherwise it skips (exit 77).
set -euo pipefail

ponder=${1:?usage: multihost_test.sh PONDER SOURCE_DIR}
source_dir=${2:?usage: multihost_test.sh PONDER SOURCE_DIR}
here=$(cd "$(dirname "$0")" && pwd)

if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: multihost_test needs root to create network namespaces" \
    "(ip netns); run it as root (CI does)"
  exit 77
fi
command -v ip >/dev/null || {
  echo "FAIL: ip not found (scripts/setup.sh installs iproute2)"
  exit 1
}

# Unique per run, so parallel runs on one machine do not collide.
tag="ponder$$"
switch="$tag-switch"
hosts=(learner actor1 actor2)
declare -A address=([learner]=10.231.0.1 [actor1]=10.231.0.2
                    [actor2]=10.231.0.3)
learner_endpoint="tcp://${address[learner]}:5555"
budget=5s
work=$(mktemp -d "/tmp/$tag.XXXXXX")
source "$here/../testing/netns_harness.sh"

# Topology: one bridge in the switch namespace, one veth pair per host.
netns_add "$switch"
ip -n "$switch" link add br0 type bridge
ip -n "$switch" link set br0 up
for host in "${hosts[@]}"; do
  netns_add "$tag-$host"
  ip -n "$switch" link add "v-$host" type veth peer name eth0 \
    netns "$tag-$host"
  ip -n "$switch" link set "v-$host" master br0 up
  ip -n "$tag-$host" addr add "${address[$host]}/24" dev eth0
  ip -n "$tag-$host" link set eth0 up
done

on() {  # on HOST COMMAND...: runs COMMAND on that host
  local host=$1
  shift
  ip netns exec "$tag-$host" "$@"
}

spawn() {  # spawn HOST COMMAND...: starts it in the background, logging
  local host=$1
  shift
  # ip execs the command, so $! is the process itself, for cleanup to kill.
  ip netns exec "$tag-$host" "$@" >"$work/$host.log" 2>&1 &
  pids+=($!)
}

flags=(--flagfile="$source_dir/deploy/experiment.flags" --budget="$budget")
"$ponder" keygen --out="$work/keys" --name=learner >/dev/null
"$ponder" keygen --out="$work/keys/clients" --name=actor >/dev/null
peer_keys=(--curve_key="$work/keys/clients/actor.key"
           --learner_key="$work/keys/learner.pub")
start_actor() {
  spawn "$1" "$ponder" actor "${flags[@]}" "${peer_keys[@]}" \
    --connect="$learner_endpoint" --actor_name="$1" --connect_timeout=60s
}

# Nothing answers yet: the probe must say so.
if on actor1 "$ponder" probe "${peer_keys[@]}" \
  --connect="$learner_endpoint" --timeout=1s >/dev/null 2>&1; then
  fail "ponder probe succeeded with no learner running"
fi

start_actor actor1
actor1=${pids[-1]}
# Give it time to find nobody there; it must keep trying, not exit.
sleep 1
kill -0 "$actor1" 2>/dev/null ||
  fail "actor1 gave up instead of waiting for the learner"
spawn learner "$ponder" learner "${flags[@]}" --bind="tcp://*:5555" \
  --curve_key="$work/keys/learner.key" --authorized_keys="$work/keys/clients" \
  --actors=2 --out="$work/multihost"
learner=${pids[-1]}

# The health check across hosts: wait until the learner answers.
answered=0
for _ in $(seq 60); do
  if on actor2 "$ponder" probe "${peer_keys[@]}" \
    --connect="$learner_endpoint" --timeout=1s >"$work/probe.log" 2>&1; then
    answered=1
    break
  fi
  kill -0 "$learner" 2>/dev/null || fail "the learner exited early"
  sleep 0.5
done
((answered)) || fail "the learner never answered ponder probe from actor2"
echo "probe from actor2: $(cat "$work/probe.log")"
if on actor2 "$ponder" probe --connect="$learner_endpoint" --timeout=1s \
  >/dev/null 2>&1; then
  fail "the learner answered a probe without keys"
fi
start_actor actor2
actor2=${pids[-1]}

# A hang is a failure too; the limit is far above the budget.
wait_for() {  # wait_for PID NAME: its exit status, or fail after 120 s
  for _ in $(seq 240); do
    if ! kill -0 "$1" 2>/dev/null; then
      local status=0
      wait "$1" || status=$?
      return "$status"
    fi
    sleep 0.5
  done
  fail "$2 still running 120 s after start"
}
wait_for "$learner" learner || fail "the learner exited with status $?"
wait_for "$actor1" actor1 || fail "actor1 exited with status $?"
wait_for "$actor2" actor2 || fail "actor2 exited with status $?"
pids=()

# The traffic really crossed the virtual network: weights (over 64 KiB for
# any useful network) went to each actor and its samples came back, far more
# than the few hundred bytes of neighbour discovery an idle link carries.
for host in actor1 actor2; do
  read -r sent received < <(ip -n "$switch" -s -j link show "v-$host" |
    /usr/bin/python3 -c 'import json,sys; s=json.load(sys.stdin)[0]["stats64"]
print(s["tx"]["bytes"], s["rx"]["bytes"])')
  echo "$host's link: $sent bytes to it, $received bytes from it"
  ((sent > 65536 && received > 4096)) ||
    fail "$host's link carried too little traffic for a run"
done

# The reference: the same experiment as `ponder run` on loopback.
"$ponder" run "${flags[@]}" --actors=2 --out="$work/loopback" \
  >"$work/run.log" 2>&1 || fail "ponder run (loopback reference) failed"

/usr/bin/python3 "$here/run_shape.py" --actors=2 "$work/multihost" \
  "$work/loopback" || fail "the multi-host run does not match the loopback run"
echo "multihost_test: passed"
