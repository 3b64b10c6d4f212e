#!/usr/bin/env bash
# One fuzz test (fuzz/CMakeLists.txt): runs a libFuzzer target a fixed
# number of times from seed 1 on its seed corpus, new inputs going to a
# fresh folder, and prints the executions, their rate and the crashes (0, or
# the test fails with libFuzzer's report and the crashing input's path).
#
#   run_fuzzer.sh FUZZER RUNS CORPUS_DIR WORK_DIR
set -euo pipefail
fuzzer=$1 runs=$2 corpus=$3 work=$4
rm -rf "$work"
mkdir -p "$work/new"
log=$work/fuzz.log
status=0
# -timeout: an input that takes 30 s is a hang, reported as a crash.
"$fuzzer" -runs="$runs" -seed=1 -timeout=30 -print_final_stats=1 \
  -artifact_prefix="$work/" "$work/new" "$corpus" >"$log" 2>&1 || status=$?
stat() { sed -n "s/^stat::$1: *//p" "$log"; }
crashes=$(find "$work" -maxdepth 1 -type f \
  \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) |
  wc -l)
echo "$(basename "$fuzzer"): $(stat number_of_executed_units) executions," \
  "$(stat average_exec_per_sec)/s, peak RSS $(stat peak_rss_mb) MB," \
  "$crashes crashes, exit $status"
if ((status != 0 || crashes != 0)); then
  tail -n 60 "$log"
  exit 1
fi
