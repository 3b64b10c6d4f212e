// The modeled clock: what each operation costs under a cost profile.
//
// A `--budget_kind=modeled` run charges every search trace, environment
// step, network evaluation, real step, episode and training update the
// seconds its cost profile says, instead of reading a clock. The counts are
// exact (budget/operation_counts.h), so a modeled budget means the same on
// every machine and a sync run is reproducible byte for byte. Profiles are
// small JSON files with their provenance written in them
// (budget/profiles/*.json, documented in docs/modeled_clock.md); the built-in
// ones are compiled into the binary, any other is read from a file:
//
//   absl::StatusOr<CostProfile> profile = CostProfile::Load("paper2019");
//   absl::StatusOr<ChargeRates> rates =
//       profile->RatesFor("cartpole", forward_flops, config.n_mcts);
//   double seconds = rates.Seconds(counts);
#ifndef PONDER_BUDGET_COST_PROFILE_H_
#define PONDER_BUDGET_COST_PROFILE_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "budget/operation_counts.h"
#include "budget/time_ledger.h"
#include "common/json.h"

namespace ponder {

// When the budget is looked at: after every charge (a run stops within one
// trace of the budget), or only between episodes (as the paper's code did,
// so the last episode may overrun).
enum class BudgetCheck { kEveryCharge, kBetweenEpisodes };

// "charge" or "episode".
const char* BudgetCheckName(BudgetCheck check);

// How deep the original's traces were over its run, when a profile says
// (its replay_depth_* keys): a trace is then charged the replay of that
// many steps from the root, whatever depth this build's search reached.
// The mean depth is `start` up to the actor's `ramp_from`-th trace, rises
// linearly to `end` at its `ramp_to`-th and stays there.
struct ReplayDepth {
  double start = 1.0;
  double end = 1.0;
  double ramp_from = 0.0;  // traces the actor has run
  double ramp_to = 0.0;

  // Steps replayed by an actor's first `traces` traces: the depth summed
  // over them, exact in double arithmetic on the integer count.
  double StepsOf(int64_t traces) const;
};

// One run's price list: a profile's costs for its environment, with the
// network's FLOPs folded in. Seconds per operation.
struct ChargeRates {
  double trace = 0.0;        // per search trace (root copy, bookkeeping)
  double search_step = 0.0;  // per environment step inside the search
  bool replay_path = false;  // a trace replays its path from the root
  // With replay_path: the original's depths, charged instead of the path.
  std::optional<ReplayDepth> replay_depth;
  double evaluation = 0.0;     // per network evaluation of one state
  double real_step = 0.0;      // per real environment step
  double episode = 0.0;        // per episode (reset, bookkeeping)
  double update = 0.0;         // per minibatch update
  double update_sample = 0.0;  // per sample in a minibatch update
  double training_call = 0.0;  // per call into training
  BudgetCheck check = BudgetCheck::kEveryCharge;

  // Modeled seconds of `counts` by category: plan (traces, search steps,
  // evaluations), act (real steps, episodes), learn (updates, calls).
  CategorySeconds Charge(const OperationCounts& counts) const;
  // Charge(counts).Total(), cheap enough to call before every trace.
  double Seconds(const OperationCounts& counts) const;
  // Search steps charged: when a trace replays its path, the original's
  // depths over the traces if the profile gives them, else path_steps;
  // without replay, the steps the search really simulated.
  double ChargedSearchSteps(const OperationCounts& counts) const;
};

class CostProfile {
 public:
  // A built-in profile's name ("paper2019", "native", "flops") or the path
  // of a profile file. Errors name the profile or file and what is wrong.
  static absl::StatusOr<CostProfile> Load(absl::string_view name_or_path);
  // Parses and validates profile text; `origin` names it in errors. Every
  // key is checked: unknown keys, a missing or negative or non-finite cost,
  // an environment section for an unknown environment (a name the registry
  // does not know, envs/registry.h; a loader's, e.g. python:FILE.py:CLASS,
  // is known by its prefix), a source for a key that does not exist.
  static absl::StatusOr<CostProfile> Parse(absl::string_view text,
                                           absl::string_view origin);
  // The names of the built-in profiles.
  static std::vector<std::string> BuiltinNames();

  // Whether the profile prices `env`: it must have a section for it (which
  // may leave costs to the default section). Another environment's costs
  // are never taken for it: InvalidArgument naming the profile, the
  // environment and `ponder calibrate`, which measures one.
  absl::Status CheckPrices(absl::string_view env) const;
  // The rates for `env` (the default section overridden by the
  // environment's), with flop_s charged on `forward_flops` per evaluation
  // and three times that per sample of an update (forward and backward),
  // and the replay depths of a run of `traces_per_step` traces per real
  // step (--n_mcts, an adaptive rule's target mean); CheckPrices' error if
  // the profile does not price `env`.
  absl::StatusOr<ChargeRates> RatesFor(absl::string_view env,
                                       double forward_flops,
                                       int traces_per_step) const;

  const std::string& name() const { return name_; }
  BudgetCheck budget_check() const { return check_; }
  // The profile as parsed, for config.json.
  const Json& json() const { return json_; }

 private:
  std::string name_;
  BudgetCheck check_ = BudgetCheck::kEveryCharge;
  // Section ("default" or an environment) -> key -> value.
  std::map<std::string, std::map<std::string, double>> sections_;
  Json json_;
};

}  // namespace ponder

#endif  // PONDER_BUDGET_COST_PROFILE_H_
