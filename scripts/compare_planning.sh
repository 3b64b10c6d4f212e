#!/usr/bin/env bash
# The planning-rule comparison of docs/adaptive_planning.md for one preset:
# one sweep of the preset's fixed n_mcts grid and every adaptive rule at one
# n_mcts (its target mean, each rule's own n_mcts list), on the preset's
# modeled budget (paper2019 costs), SEEDS seeds (default 5); its tables and
# figures show both.
#
#   [SEEDS=10] scripts/compare_planning.sh PRESET N_MCTS OUT   # e.g. paper-cartpole 8 sweeps/cartpole
#
# PONDER names the binary (default build/cli/ponder). The runs are named as
# in any sweep (n8-s1, kl-n8-s1, paper-s1), so an OUT that holds the fixed
# grid, or an earlier comparison, is extended in place.
set -euo pipefail
preset=$1 n_mcts=$2 out=$3
ponder=${PONDER:-build/cli/ponder}
seeds=${SEEDS:-5}
own=()
for rule in visit_cap kl pcr gumbel; do
  own+=(--rule_n_mcts="$rule=$n_mcts")
done
"$ponder" sweep --preset="$preset" --seeds="$seeds" \
  --planning=fixed,paper,visit_cap,kl,pcr,gumbel "${own[@]}" --out="$out"
