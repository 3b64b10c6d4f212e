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
# spec naming their union (plot/sweep_files.py) and aggregates what is there
# (--allow_missing: the rules at the other n_mcts were never run).
set -euo pipefail
preset=$1 n_mcts=$2 out=$3
ponder=${PONDER:-build/cli/ponder}
plot="$(dirname "$0")/../plot"
seeds=${SEEDS:-5}
rules=paper,visit_cap,kl,pcr,gumbel
"$ponder" sweep --preset="$preset" --seeds="$seeds" --plot=false --out="$out"
fixed_spec=$(python3 "$plot/sweep_files.py" spec "$out")
"$ponder" sweep --preset="$preset" --seeds="$seeds" --planning=$rules \
  --n_mcts="$n_mcts" --plot=false --out="$out"
combined=$out-combined
rm -rf "$combined"
python3 - "$plot" "$out" "$combined" "$fixed_spec" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[1])
import sweep_files
out, combined, fixed = sys.argv[2], sys.argv[3], json.loads(sys.argv[4])
rules = sweep_files.read_spec(out)
union = dict(fixed)
union["planning"] = ["fixed"] + rules["planning"]
union["n_mcts"] = sorted(set(fixed["n_mcts"]) | set(rules["n_mcts"]))
sweep_files.link_runs(out, combined)
sweep_files.write_spec(combined, union)
PY
"$ponder" sweep --aggregate="$combined" --allow_missing --noplot
"$ponder" plot "$combined"
