#!/usr/bin/env bash
# A sweep's job array cancelled midway (scancel), then submit.sh again: it
# submits only the runs that have not finished, and the sweep ends with the
# sweep.csv of the same sweep in one process. The aggregation after the
# cancelled array still runs (afterany) and says the sweep is incomplete.
#
#   slurm_resubmit_test.sh PONDER
set -euo pipefail
ponder=${1:?usage: slurm_resubmit_test.sh PONDER}
slurm_test=slurm_resubmit_test
source "$(dirname "$0")/harness.sh"

one_process_sweep "$work/one"
# One task at a time, so that the cancel finds runs done, running and
# waiting.
emit_sweep "$work/slurm" --parallel=1
submit_sweep "$work/slurm"
first_array=$array_job first_aggregate=$aggregate_job
deadline=$((SECONDS + 120))
until [[ -n $(grep -l '"finished":true' "$work"/slurm/runs/*/summary.json \
              2>/dev/null) ]]; do
  ((SECONDS < deadline)) || fail "no run finished within 120 s"
  sleep 0.1
done
scancel "$first_array"
wait_jobs 300 "$first_array" "$first_aggregate"
finished=$(grep -l '"finished":true' "$work"/slurm/runs/*/summary.json | wc -l)
((finished < 4)) || fail "every run finished before the cancel"
grep -q "\*\*Incomplete:\*\* $finished of 4 runs finished; missing" \
  "$work/slurm/results.md" ||
  fail "the aggregation after the cancel: $(head -n 6 "$work/slurm/results.md")"
started=$(find "$work/slurm/runs" -mindepth 1 -maxdepth 1 | wc -l)
echo "cancelled with $finished of 4 runs finished, $((started - finished))" \
  "cut short; the aggregation ran anyway"

# The runs the cancel left unfinished, by index, as --array writes them.
unfinished=$(python3 - "$work/slurm" <<'PY'
import json, os, sys
left = []
for i, run in enumerate(["n1-s1", "n1-s2", "n4-s1", "n4-s2"]):
    try:
        with open(os.path.join(sys.argv[1], "runs", run, "summary.json")) as f:
            if json.load(f).get("finished", False):
                continue
    except OSError:
        pass
    left.append(i)
ranges = []
for i in left:
    if ranges and ranges[-1][1] == i - 1:
        ranges[-1][1] = i
    else:
        ranges.append([i, i])
print(",".join(str(a) if a == b else "%d-%d" % (a, b) for a, b in ranges))
PY
)
submit_sweep "$work/slurm"
[[ $array_indexes == "$unfinished" ]] ||
  fail "resubmitted indexes '$array_indexes', but '$unfinished' had not finished"
wait_jobs 300 "$array_job" "$aggregate_job"
cmp "$work/one/sweep.csv" "$work/slurm/sweep.csv" ||
  fail "after the resubmission sweep.csv differs from the one-process sweep's"
echo "resubmitted indexes $array_indexes only; sweep.csv is byte-identical to" \
  "the one-process sweep's"
echo "PASS: $slurm_test"
