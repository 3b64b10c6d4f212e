#!/usr/bin/env bash
# Ponder's main job in one command: set up, build, then run a short CartPole
# planning-budget sweep that shows the trade-off between thinking (traces per
# real step) and acting/learning under a fixed time budget, and point at the
# table and the figures. About three minutes on 2 cores after the build.
#
#   ./scripts/demo.sh                 # results in sweeps/demo-cartpole/
#   ./scripts/demo.sh sweeps/other    # another folder
#
# Rerunning resumes: finished runs are kept, unfinished ones redone.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
out="${1:-sweeps/demo-cartpole}"
./build/cli/ponder sweep --env=cartpole --n_mcts=1,4,16,64,256 --seeds=2 \
  --budget=10s --out="$out"
echo
sed -n '/^| n_mcts | runs/,/^$/p' "$out/results.md"
echo "Table and time split: $out/results.md (per run: $out/sweep.csv)"
echo "Figures: $out/figures/tradeoff.png, learning_curves.png, time_split.png"
