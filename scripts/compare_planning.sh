#!/usr/bin/env bash
# The planning-rule comparison of docs/adaptive_planning.md for one preset:
# the preset's fixed n_mcts grid, then every adaptive rule at one n_mcts (its
# target mean), both on the preset's modeled budget (paper2019 costs), SEEDS seeds
# (default 5); then
# one table and figure over both.
#
#   [SEEDS=10] scripts/compare_planning.sh PRESET N_MCTS OUT   # e.g. paper-cartpole 8 sweeps/cartpole
#
# PONDER names the binary (default build/cli/ponder). A sweep's grid is
# rules x n_mcts, so the fixed grid and the rules at one n_mcts are two
# sweeps of one directory; OUT-combined/ links both sets of runs under a
# sweep.json naming their union and aggregates what is there
# (--allow_missing: the rules at the other n_mcts were never run).
set -euo pipefail
preset=$1 n_mcts=$2 out=$3
ponder=${PONDER:-build/cli/ponder}
seeds=${SEEDS:-5}
rules=paper,visit_cap,kl,pcr,gumbel
"$ponder" sweep --preset="$preset" --seeds="$seeds" --plot=false --out="$out"
cp "$out/sweep.json" "$out/fixed-sweep.json"
"$ponder" sweep --preset="$preset" --seeds="$seeds" --planning=$rules \
  --n_mcts="$n_mcts" --plot=false --out="$out"
combined=$out-combined
rm -rf "$combined" && mkdir -p "$combined/runs"
for run in "$out"/runs/*; do ln -s "$(realpath "$run")" "$combined/runs/"; done
python3 - "$out" "$combined" <<'PY'
import json, sys
out, combined = sys.argv[1:]
fixed = json.load(open(f"{out}/fixed-sweep.json"))
rules = json.load(open(f"{out}/sweep.json"))
union = dict(fixed)
union["planning"] = ["fixed"] + rules["planning"]
union["n_mcts"] = sorted(set(fixed["n_mcts"]) | set(rules["n_mcts"]))
json.dump(union, open(f"{combined}/sweep.json", "w"), indent=2)
PY
"$ponder" sweep --aggregate="$combined" --allow_missing --noplot
"$ponder" plot "$combined"
