#!/usr/bin/env bash
# A sweep on a real Slurm cluster through the scripts `ponder sweep
# --emit=slurm` writes: submit.sh submits the job array (one task per run)
# and the aggregation after it. Its sweep.csv is byte-identical to the same
# sweep in one process. Then a sweep with one task made to fail (another
# process holds its run's lock, as a duplicate task would): the aggregation
# still runs (afterany) and names the missing run in results.md.
#
#   slurm_sweep_test.sh PONDER
set -euo pipefail
ponder=${1:?usage: slurm_sweep_test.sh PONDER}
slurm_test=slurm_sweep_test
source "$(dirname "$0")/harness.sh"

one_process_sweep "$work/one"

emit_sweep "$work/slurm"
# The failing sweep's index 1 (n1-s2) finds its lock held.
emit_sweep "$work/failing"
mkdir -p "$work/failing/locks"
python3 -c 'import fcntl, sys, time
f = open(sys.argv[1], "a"); fcntl.flock(f, fcntl.LOCK_EX)
print("locked", flush=True); time.sleep(600)' \
  "$work/failing/locks/n1-s2.lock" >"$work/holder.log" &
holder=$!
trap 'kill $holder 2>/dev/null; cleanup' EXIT
until grep -q locked "$work/holder.log"; do sleep 0.1; done

submit_sweep "$work/slurm"
whole_array=$array_job whole_aggregate=$aggregate_job
submit_sweep "$work/failing"
wait_jobs 300 "$whole_array" "$whole_aggregate" "$array_job" "$aggregate_job"

cmp "$work/one/sweep.csv" "$work/slurm/sweep.csv" ||
  fail "the Slurm sweep's sweep.csv differs from the one-process sweep's"
echo "the Slurm sweep's sweep.csv is byte-identical to the one-process sweep's"
[[ $(job_states "$whole_aggregate") == "COMPLETED 0:0" ]] ||
  fail "the aggregation ended $(job_states "$whole_aggregate")"

states=$(job_states "$array_job" | sort | uniq -c | xargs)
[[ $states == "3 COMPLETED 0:0 1 FAILED 2:0" ]] ||
  fail "the failing sweep's tasks ended: $states"
[[ $(job_states "$aggregate_job") == "COMPLETED 0:0" ]] ||
  fail "the failing sweep's aggregation ended $(job_states "$aggregate_job")"
grep -q "3 of 4 runs finished; missing (index name): 1 n1-s2;" \
  "$work/failing/results.md" ||
  fail "results.md does not name the missing run: $(head -n 8 "$work/failing/results.md")"
[[ $(wc -l <"$work/failing/sweep.csv") == 4 ]] ||
  fail "the failing sweep's sweep.csv has not 3 runs"
echo "one task failed (FAILED 2:0); the aggregation named it and kept the other 3"
echo "PASS: $slurm_test"
