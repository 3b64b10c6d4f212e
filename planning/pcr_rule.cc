#include "planning/pcr_rule.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/status_macros.h"
#include "planning/random_draws.h"

namespace ponder {

const RuleRegistration& PcrRule::Registration() {
  static const auto* const registration = new RuleRegistration{
      .name = "pcr",
      .options =
          {{"pcr_full_probability",
            "--planning=pcr: the share of steps that search fully and train "
            "the policy (KataGo's 0.25).",
            Field(&PlanningOptions::pcr, &PcrOptions::full_probability,
                  UnitInterval(false))},
           {"pcr_cheap_ratio",
            "--planning=pcr: a cheap search's traces over a full one's "
            "(KataGo's 100/600); both follow from it, the share and "
            "--n_mcts.",
            Field(&PlanningOptions::pcr, &PcrOptions::cheap_ratio,
                  UnitInterval(false))},
           {"pcr_cheap_value_weight",
            "--planning=pcr: the loss weight of a cheap search's value "
            "target (its policy target's is 0).",
            Field(&PlanningOptions::pcr, &PcrOptions::cheap_value_weight,
                  UnitInterval(true))}},
      // n_full = (n_mcts - (1 - p) n_cheap) / p, rounded up.
      .max_traces =
          [](const PlanningOptions& options, int n_mcts) {
            return static_cast<int>(
                std::min(1e9, std::ceil(n_mcts / options.pcr.full_probability)));
          },
      .make =
          [](const PlanningOptions& options, int n_mcts) {
            return std::make_unique<PcrRule>(options.pcr, n_mcts);
          }};
  return *registration;
}

PcrRule::PcrRule(const PcrOptions& options, int n_mcts) : options_(options) {
  const double p = options.full_probability;
  const double r = options.cheap_ratio;
  // r / (p + (1 - p) r) <= 1, so n_cheap <= n_mcts <= n_full.
  n_cheap_ = std::max(
      1, static_cast<int>(std::lround(r * n_mcts / (p + (1.0 - p) * r))));
  n_full_ = (n_mcts - (1.0 - p) * n_cheap_) / p;
}

absl::StatusOr<StepPlan> PcrRule::PlanStep(const StepContext& context,
                                           RootSearch* search) {
  // Both draws every step, so a step's draws do not depend on the last
  // step's outcome.
  const bool full = OpenUnitUniform(rng_) < options_.full_probability;
  const double floor = std::floor(n_full_);
  const bool round_up = OpenUnitUniform(rng_) < n_full_ - floor;
  const int traces =
      full ? static_cast<int>(floor) + (round_up ? 1 : 0) : n_cheap_;
  PONDER_RETURN_IF_ERROR(search->Run(traces).status());
  StepPlan plan;
  if (!full) {
    plan.policy_weight = 0.0f;
    plan.value_weight = static_cast<float>(options_.cheap_value_weight);
  }
  return plan;
}

}  // namespace ponder
