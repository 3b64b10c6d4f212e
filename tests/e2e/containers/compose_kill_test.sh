#!/usr/bin/env bash
# Actors killed mid-run: the learner carries on and the run finishes.
# Two ways, one actor container each:
# - `docker kill` of the container;
# - a crash inside it (SIGKILL to the actor process): the container exits
#   137, and the compose file's `restart: on-failure` brings it back; the
#   returning actor takes the slot its predecessor left (the roster gives a
#   departed slot to the next newcomer) and plays on in it.
#
#   compose_kill_test.sh SOURCE_DIR IMAGE
#
# Skips (77) without root or a Docker engine.
set -euo pipefail
source "$(dirname "$0")/harness.sh" compose_kill "$@"

start_run 3 --budget=30s
mapfile -t actors < <(containers_of actor)
((${#actors[@]} == 3)) || fail "${#actors[@]} actor containers, not 3"
killed=${actors[0]}
crashed=${actors[1]}
docker kill "$killed" >/dev/null
# With `init: true` the container's first process is Docker's init; the
# actor is its child.
init=$(docker inspect -f '{{.State.Pid}}' "$crashed")
kill -KILL "$(pgrep -P "$init")"

learner=$(containers_of learner)
code=$(docker wait "$learner")
((code == 0)) || fail "the learner exited with status $code"
summary=$(run_file summary.json)
[[ $(json "$summary" 'd["finished"]') == True ]] ||
  fail "the run did not finish: $(cat "$summary")"

restarts() { docker inspect -f '{{.RestartCount}}' "$1"; }
# Docker counts `docker kill` as stopped by hand: no restart policy applies.
[[ $(restarts "$killed") == 0 &&
   $(docker inspect -f '{{.State.Running}}' "$killed") == false ]] ||
  fail "the container stopped with docker kill came back"
(($(restarts "$crashed") >= 1)) ||
  fail "restart: on-failure did not bring the crashed actor's container back"
# Both departed; the returning actor took one of the departed slots (the
# first free one) rather than a fourth: three slots, one held by two
# processes.
[[ $(json "$summary" 'd["departures"]') == 2 ]] ||
  fail "the learner counted $(json "$summary" 'd["departures"]') departures, not 2"
slots=$(json "$(run_file budget.json)" \
  'sorted(p["processes"] for p in d["processes"] if p["name"].startswith("actor-"))')
[[ $slots == "[1, 1, 2]" ]] ||
  fail "the actor slots were held by $slots processes, not [1, 1, 2]"
echo "compose_kill_test: passed; slots held by $slots processes;" \
  "$(cat "$summary")"
