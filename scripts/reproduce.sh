#!/usr/bin/env bash
# The reproduction of docs/reproduction.md: the paper's three experiments at
# the paper's full budgets on the modeled clock of the original
# implementation's costs (budget/profiles/paper2019.json), then the CartPole
# sweep under the native and flops profiles and under paper2019 with its
# least certain cost (evaluation_s) scaled by 1/4 and 4, and the MountainCar
# investigation. Modeled runs do not depend on the machine or its load, so
# every sweep uses every core. About two and a half hours on 2 cores.
#
#   ./scripts/reproduce.sh [OUT_DIR]     # default sweeps/reproduction
#   PONDER=build-x/cli/ponder ./scripts/reproduce.sh
#
# Each sweep resumes where it stopped when rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
ponder="${PONDER:-./build/cli/ponder}"
out="${1:-sweeps/reproduction}"
mkdir -p "$out"

# The presets: 500 s, 150 min and 270 min under paper2019, sync, one actor.
"$ponder" sweep --preset=paper-cartpole --out="$out/cartpole-paper2019"
"$ponder" sweep --preset=paper-mountaincar --out="$out/mountaincar-paper2019"
"$ponder" sweep --preset=paper-racecar --out="$out/racecar-paper2019"

# MountainCar: the faithful preset does not learn. The investigation's
# ablations at n_mcts 32 (seeds 1-3; the faithful runs are the preset's),
# return value targets over the preset's grid, and with greedy actions too
# (the mountaincar-return-greedy preset), its grid extended to 512.
"$ponder" sweep --preset=paper-mountaincar --n_mcts=32 --seeds=3 \
  --argmax_actions --out="$out/mountaincar-argmax"
"$ponder" sweep --preset=paper-mountaincar --n_mcts=32 --seeds=3 \
  --c_end=5 --out="$out/mountaincar-c5"
"$ponder" sweep --preset=paper-mountaincar --value_target=return \
  --out="$out/mountaincar-return"
"$ponder" sweep --preset=mountaincar-return-greedy \
  --n_mcts=4,8,16,32,64,128,256,512 --out="$out/mountaincar-return-greedy"

# One CartPole sweep per cost structure. Each budget buys the same number of
# full-buffer training updates as paper2019's 500 s (an update of 16 costs
# 4.743 ms there, 84.8 us under native, 6.46 ms under flops).
"$ponder" sweep --preset=paper-cartpole --cost_profile=native --budget=8.9s \
  --out="$out/cartpole-native"
"$ponder" sweep --preset=paper-cartpole --cost_profile=flops --budget=681s \
  --out="$out/cartpole-flops"

# Sensitivity of the CartPole optimum to paper2019's least certain cost.
for scale in 0.25 4; do
  profile="$out/paper2019-evaluation-x$scale.json"
  /usr/bin/python3 - "$scale" "$profile" <<'PY'
import json, sys
scale, path = float(sys.argv[1]), sys.argv[2]
profile = json.load(open("budget/profiles/paper2019.json"))
profile["name"] = "paper2019-evaluation-x%g" % scale
profile["description"] = ("paper2019 with evaluation_s x%g, for the "
                          "sensitivity of the optimum (docs/reproduction.md)"
                          % scale)
profile["costs"]["default"]["evaluation_s"] *= scale
profile["sources"]["default.evaluation_s"] = "paper2019's x%g" % scale
json.dump(profile, open(path, "w"), indent=2)
PY
  "$ponder" sweep --preset=paper-cartpole --cost_profile="$profile" --seeds=5 \
    --out="$out/cartpole-evaluation-x$scale"
done

/usr/bin/python3 plot/compare_profiles.py "$out/figures" \
  paper2019="$out/cartpole-paper2019" native="$out/cartpole-native" \
  flops="$out/cartpole-flops"
/usr/bin/python3 plot/compare_profiles.py "$out/figures-sensitivity" \
  "evaluation x0.25=$out/cartpole-evaluation-x0.25" \
  paper2019="$out/cartpole-paper2019" "evaluation x4=$out/cartpole-evaluation-x4"
run_dir() { /usr/bin/python3 plot/sweep_files.py run_dir "$@"; }
runs=()
for seed in 1 2 3; do
  runs+=("search targets (paper)=$(run_dir "$out/mountaincar-paper2019" n32-s$seed)")
done
for seed in 1 2 3; do
  runs+=("return targets=$(run_dir "$out/mountaincar-return" n32-s$seed)")
done
/usr/bin/python3 plot/mountaincar_diagnosis.py "$out/figures" "${runs[@]}"
/usr/bin/python3 plot/racecar_reference.py \
  ../shared/reference/paper_racecar_runs.csv "$out/racecar-paper2019" \
  "$out/figures"
