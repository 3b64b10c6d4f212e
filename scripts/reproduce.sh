#!/usr/bin/env bash
# The reproduction of docs/reproduction.md: the paper's three experiments as
# Ponder presets, with budgets scaled down (C++ runs a trace 100-200x faster
# than the original Python) and CPU budgets, so that results do not depend
# on what else the machine is doing; two runs at a time, which a CPU budget
# keeps fair. About 1500 CPU seconds in all.
#
#   ./scripts/reproduce.sh [OUT_DIR]     # default sweeps/reproduction
#   PONDER=build-x/cli/ponder ./scripts/reproduce.sh
#
# Each sweep resumes where it stopped when rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
ponder="${PONDER:-./build/cli/ponder}"
out="${1:-sweeps/reproduction}"
common=(--budget_kind=cpu --parallel=2)

# CartPole: 500 s -> 10 s, 3 seeds; the grid extended past the preset's 64
# to find where more thinking stops paying.
"$ponder" sweep --preset=paper-cartpole --budget_scale=0.02 \
  --n_mcts=1,2,4,8,16,32,64,128,256 "${common[@]}" --out="$out/cartpole"
# RaceCar: 270 min -> 32.4 s, the original's recorded grid, 2 seeds.
"$ponder" sweep --preset=paper-racecar --budget_scale=0.002 \
  --n_mcts=16,32,64,128 --seeds=2 "${common[@]}" --out="$out/racecar"
# MountainCar: 150 min -> 54 s, 2 seeds.
"$ponder" sweep --preset=paper-mountaincar --budget_scale=0.006 \
  --n_mcts=8,16,32,64 --seeds=2 "${common[@]}" --out="$out/mountaincar"
# RaceCar again at twice the budget (64.8 s): where does the peak go with
# more time?
"$ponder" sweep --preset=paper-racecar --budget_scale=0.004 \
  --n_mcts=16,32,64,128 --seeds=2 "${common[@]}" --out="$out/racecar-2x"
