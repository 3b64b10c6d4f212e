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

export ACTORS=3
write_flags --budget=30s
compose up --no-build -d learner actor
await_state running
sleep 3  # into the budget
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
echo "docker kill: the container restarted $(restarts "$killed") times;" \
  "the crash: $(restarts "$crashed") times"
cat "$(run_file budget.json)" | python3 -c 'import json,sys; d=json.load(sys.stdin); [print(p["name"], p.get("processes")) for p in d["processes"]]'
echo "departures: $(json "$summary" 'd.get("departures")')"
echo "compose_kill_test: passed; $(cat "$summary")"
