# Sourced by every Slurm test after it sets slurm_test (its name) and
# ponder (the binary): exits 77 (ctest's skip), saying why, unless a Slurm
# cluster answers here (tests/e2e/slurm/cluster.sh start, which
# scripts/test.sh slurm runs); then gives the test a work folder and the
# functions below. The cluster's storage is this host's, so the work folder
# is shared with every task.
if ! command -v sbatch >/dev/null; then
  echo "SKIP: $slurm_test needs Slurm's clients (scripts/setup.sh --slurm)" \
    "and a cluster (scripts/test.sh slurm starts one)"
  exit 77
fi
if [[ -z ${SLURM_CONF:-} ]] || ! sinfo -h >/dev/null 2>&1; then
  echo "SKIP: $slurm_test: no Slurm cluster answers (SLURM_CONF=${SLURM_CONF:-unset});" \
    "scripts/test.sh slurm starts one with" \
    "tests/e2e/slurm/cluster.sh"
  exit 77
fi
work=$(mktemp -d "/tmp/ponder-$slurm_test.XXXXXX")
jobs_to_cancel=()
cleanup() {
  ((${#jobs_to_cancel[@]})) && scancel "${jobs_to_cancel[@]}" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "FAIL: $slurm_test: $*"
  exit 1
}

# A modeled CartPole sweep: its runs are the same on any node, under any
# load, in one process or in many.
sweep_flags=(--env=cartpole --n_mcts=1,4 --seeds=2 --budget=2s
             --budget_kind=modeled --schedule=sync --cost_profile=paper2019
             --noplot)

# one_process_sweep DIR: the sweep of sweep_flags in one process, in DIR.
one_process_sweep() {
  "$ponder" sweep "${sweep_flags[@]}" --out="$1" >"$1.log" 2>&1 ||
    fail "the one-process sweep failed: $(tail -n 5 "$1.log")"
}

# emit_sweep DIR FLAG...: the Slurm scripts of that sweep in DIR, one CPU a
# task (the cluster's four run four tasks at a time).
emit_sweep() {
  local dir=$1
  shift
  "$ponder" sweep "${sweep_flags[@]}" --emit=slurm --slurm_cpus_per_task=1 \
    "$@" --out="$dir" >/dev/null
}

# submit_sweep DIR: runs DIR's submit.sh, sets array_job (empty if nothing
# was left to run), array_indexes and aggregate_job, and prints what it
# printed.
submit_sweep() {
  local out
  out=$(sh "$1/slurm/submit.sh") || fail "submit.sh failed: $out"
  echo "$out"
  array_job=$(sed -n 's/^array job: \([0-9]*\).*/\1/p' <<<"$out")
  array_indexes=$(sed -n 's/^array job: .*(indexes \(.*\))$/\1/p' <<<"$out")
  aggregate_job=$(sed -n 's/^aggregation job: \([0-9]*\)$/\1/p' <<<"$out")
  [[ -n $aggregate_job ]] || fail "submit.sh named no aggregation job: $out"
  jobs_to_cancel+=($array_job $aggregate_job)
}

# wait_jobs SECONDS JOB...: until none of the jobs (array jobs: any of their
# tasks) is pending, running or completing.
wait_jobs() {
  local deadline=$((SECONDS + $1)) ids
  shift
  ids=$(IFS=,; echo "$*")
  while [[ -n $(squeue -h -j "$ids" -o %i 2>/dev/null) ]]; do
    if ((SECONDS >= deadline)); then
      squeue -j "$ids"
      fail "jobs $ids still queued after $1 s"
    fi
    sleep 0.5
  done
}

# job_states JOB: "STATE EXIT" per job, or per task of an array job.
job_states() {
  scontrol show job -o "$1" |
    sed -n 's/.*JobState=\([A-Z_]*\) .*ExitCode=\([0-9:]*\).*/\1 \2/p'
}
