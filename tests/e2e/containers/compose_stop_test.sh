#!/usr/bin/env bash
# `docker stop` of the learner container mid-run (what `docker-compose stop`
# or a host shutting down does): within the compose file's grace period the
# learner writes its report and its checkpoint and exits 0, and the run
# directory says the run did not finish, with a resume point to continue it
# from (docs/run_directory.md).
#
#   compose_stop_test.sh SOURCE_DIR IMAGE
#
# Skips (77) without root or a Docker engine.
set -euo pipefail
source "$(dirname "$0")/harness.sh" compose_stop "$@"

# Long enough that the stop comes well before the end.
start_run 2 --budget=300s

learner=$(containers_of learner)
grace=$(docker inspect -f '{{.Config.StopTimeout}}' "$learner")
[[ $grace == 60 ]] ||
  fail "the learner's stop timeout is '$grace', not the compose file's 60 s"
docker stop "$learner" >/dev/null
# SIGKILL at the end of the grace period would leave 137.
code=$(docker inspect -f '{{.State.ExitCode}}' "$learner")
((code == 0)) || fail "the stopped learner exited with status $code"

for file in summary.json budget.json config.json; do
  json "$(run_file "$file")" 'len(d)' >/dev/null ||
    fail "the stopped learner left no valid $file"
done
[[ $(json "$(run_file summary.json)" 'd["finished"]') == False ]] ||
  fail "summary.json of a stopped run says finished"
[[ $(json "$(run_file progress.json)" 'd["state"]') != running ]] ||
  fail "progress.json still says running"
for file in checkpoint.bin checkpoints/resume.pb; do
  [[ -s $(run_file "$file") ]] || fail "the stopped learner left no $file"
done
echo "compose_stop_test: passed; $(cat "$(run_file summary.json)")"
