#!/usr/bin/env bash
# The reproduction of docs/reproduction.md: the paper's three experiments as
# Ponder presets, with budgets scaled down (C++ runs a trace 100-200x faster
# than the original Python) and CPU budgets, so that results do not depend
# on what else the machine is doing. One run at a time: about 40 minutes.
#
#   ./scripts/reproduce.sh [OUT_DIR]     # default sweeps/reproduction
#   PONDER=build-x/cli/ponder ./scripts/reproduce.sh
#
# Each sweep resumes where it stopped when rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
ponder="${PONDER:-./build/cli/ponder}"
out="${1:-sweeps/reproduction}"
common=(--budget_kind=cpu)

# CartPole: 500 s -> 10 s; the grid extended past the preset's 64 to find
# where more thinking stops paying.
"$ponder" sweep --preset=paper-cartpole --budget_scale=0.02 \
  --n_mcts=1,2,4,8,16,32,64,128,256 "${common[@]}" --out="$out/cartpole"
# MountainCar: 150 min -> 45 s.
"$ponder" sweep --preset=paper-mountaincar --budget_scale=0.005 \
  "${common[@]}" --out="$out/mountaincar"
# RaceCar: 270 min -> 64.8 s; its policy-entropy maps for 16 and 64.
"$ponder" sweep --preset=paper-racecar --budget_scale=0.004 \
  "${common[@]}" --out="$out/racecar"
