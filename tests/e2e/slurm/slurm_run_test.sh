#!/usr/bin/env bash
# One distributed run on a real Slurm cluster from `ponder run --emit=slurm`:
# a learner and two actors as the three tasks of one job, with CURVE keys
# made in the job and the actors finding the learner through the run
# directory. It finishes with both actors in episodes.csv. A job whose
# learner fails ends with the learner's exit status, its actors stopped.
#
#   slurm_run_test.sh PONDER
set -euo pipefail
ponder=${1:?usage: slurm_run_test.sh PONDER}
slurm_test=slurm_run_test
source "$(dirname "$0")/harness.sh"

flags=(--env=cartpole --n_mcts=4 --budget=3s --budget_kind=modeled
       --cost_profile=paper2019 --schedule=sync --actors=2)
for run in ok failing; do
  "$ponder" run "${flags[@]}" --emit=slurm --out="$work/$run" >/dev/null
done
# A file no run directory holds before its run: the learner refuses the
# directory (exit 2, a usage error).
touch "$work/failing/stray"
ok_job=$(sbatch --parsable "$work/ok/slurm/run.sbatch")
failing_job=$(sbatch --parsable "$work/failing/slurm/run.sbatch")
jobs_to_cancel+=("$ok_job" "$failing_job")
wait_jobs 300 "$ok_job" "$failing_job"

[[ $(job_states "$ok_job") == "COMPLETED 0:0" ]] ||
  fail "the run's job ended $(job_states "$ok_job"): $(cat "$work"/ok/slurm/job-*.out)"
python3 - "$work/ok" <<'PY' || fail "the run did not finish with both actors"
import csv, json, os, sys
run = sys.argv[1]
with open(os.path.join(run, "summary.json")) as f:
    summary = json.load(f)
with open(os.path.join(run, "episodes.csv"), newline="") as f:
    actors = sorted({row["actor"] for row in csv.DictReader(f)})
print("finished: %s, %d episodes, actors in episodes.csv: %s"
      % (summary["finished"], summary["episodes"], " ".join(actors)))
sys.exit(not (summary["finished"] and actors == ["actor-0", "actor-1"]))
PY
[[ $(job_states "$failing_job") == "FAILED 2:0" ]] ||
  fail "the failing learner's job ended $(job_states "$failing_job")"
grep -q "is not empty and holds no run (it has stray)" \
  "$work/failing/logs/learner.log" ||
  fail "the failing learner says: $(cat "$work/failing/logs/learner.log")"
echo "a failing learner's job ended FAILED 2:0, its exit status"
echo "PASS: $slurm_test"
