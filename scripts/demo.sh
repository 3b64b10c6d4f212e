#!/usr/bin/env bash
# Ponder's main job in one command: set up, build, then run a CartPole
# planning-budget sweep that shows the trade-off between thinking (traces per
# real step) and acting/learning under a fixed time budget; `ponder sweep`
# prints the results table and where the tables and figures are. The budget
# is the paper's 500 s on the modeled clock of the original implementation's
# costs (budget/profiles/paper2019.json), so the table is the same on every
# machine and load; the runs use every core.
# Under a minute on 2 cores after the build.
#
#   ./scripts/demo.sh                 # results in sweeps/demo-cartpole/
#   ./scripts/demo.sh sweeps/other    # another folder
#
# Rerunning resumes: finished runs are kept, unfinished ones redone.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
out="${1:-sweeps/demo-cartpole}"
./build/cli/ponder sweep --env=cartpole --n_mcts=1,2,8,32,256 --seeds=3 \
  --budget=500s --budget_kind=modeled --cost_profile=paper2019 --out="$out"
