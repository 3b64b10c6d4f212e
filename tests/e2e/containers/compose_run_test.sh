#!/usr/bin/env bash
# `docker-compose up` of the compose cluster with three actors runs a short
# experiment to its budget: the learner exits 0, summary.json in the `runs`
# volume says finished with the budget spent and no message refused,
# episodes.csv has episodes of all three actors, and the files belong to
# the image's user (uid 10001).
#
#   compose_run_test.sh SOURCE_DIR IMAGE
#
# Skips (77) without root or a Docker engine.
set -euo pipefail
source "$(dirname "$0")/harness.sh" compose_run "$@"

export ACTORS=3
write_flags --budget=30s
# As the compose file's header says: name the services, so that the one-shot
# `keys` service exiting does not stop the others.
status=0
compose up --no-build --exit-code-from learner learner actor || status=$?
((status == 0)) || fail "the learner exited with status $status"

summary=$(run_file summary.json)
budget=$(run_file budget.json)
[[ -f $summary ]] || fail "no summary.json in the runs volume"
[[ $(json "$summary" 'd["finished"]') == True ]] ||
  fail "summary.json does not say finished: $(cat "$summary")"
# Spent to the budget (the overshoot bound as in tests/e2e/crash_test.cc).
json "$budget" 'd["elapsed_s"] >= d["budget_s"] and d["overshoot_s"] < 3' |
  grep -qx True || fail "the budget was not spent as set: $(cat "$budget")"
# Honest actors' messages are never refused: with three async actors the
# search's values drift past the learner's value bound within 30 s, and
# the actors clamp them before sending (actor/episode_targets.h).
[[ $(json "$summary" 'd["bad_messages"]') == 0 ]] ||
  fail "the learner refused $(json "$summary" 'd["bad_messages"]') honest message(s)"
actors=$(python3 -c 'import csv, sys; print(len({r["actor"] for r in csv.DictReader(open(sys.argv[1]))}))' \
  "$(run_file episodes.csv)")
((actors == 3)) || fail "episodes.csv has episodes of $actors actors, not 3"

# Every file and folder of the run belongs to the image's user.
strangers=$(find "$(dirname "$summary")" \( ! -uid 10001 -o ! -gid 10001 \) -print)
[[ -z $strangers ]] || fail "not owned by 10001:10001: $strangers"
echo "compose_run_test: passed; $(cat "$summary")"
