#!/usr/bin/env bash
# Ponder's main job in one command: set up, build, then answer "how many
# search traces per real step should a CartPole agent spend?" under the
# paper's fixed time budget: a sweep of n_mcts = 1, 2, 4, 8, 12, 32, 128
# traces per step, 10 seeds each, on the paper's 500 s charged on the
# modeled clock of the original implementation's costs
# (budget/profiles/paper2019.json), so the table is the same on every
# machine and load; the runs use every core. `ponder sweep` prints the
# results table (mean, standard error and 95% bootstrap interval per n_mcts,
# the paired difference to the best) and the recommendation: the range of
# n_mcts that cannot be told apart from the best at 95%, the best with its
# interval, and the budgets that are worse.
# About 3 minutes on 2 idle cores after the build (277 CPU seconds, README.md).
#
#   ./scripts/demo.sh                 # results in sweeps/demo-cartpole/
#   ./scripts/demo.sh sweeps/other    # another folder
#
# Rerunning resumes: finished runs are kept, unfinished ones redone.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
out="${1:-sweeps/demo-cartpole}"
./build/cli/ponder sweep --preset=paper-cartpole --n_mcts=1,2,4,8,12,32,128 \
  --seeds=10 --out="$out"
