#include "planning/playout_cap.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "planning/random_draws.h"

namespace ponder {

absl::StatusOr<std::unique_ptr<PlayoutCapBudget>> PlayoutCapBudget::Create(
    const PcrOptions& options, int n_bar) {
  PONDER_RETURN_IF_ERROR(options.Validate());
  if (n_bar < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "pcr: the mean traces per step must be >= 1, got ", n_bar));
  }
  return std::unique_ptr<PlayoutCapBudget>(
      new PlayoutCapBudget(options, n_bar));
}

PlayoutCapBudget::PlayoutCapBudget(const PcrOptions& options, int n_bar)
    : options_(options) {
  const double p = options.full_probability;
  const double r = options.cheap_ratio;
  // r / (p + (1 - p) r) <= 1, so n_cheap <= n_bar <= n_full.
  n_cheap_ = std::max(
      1, static_cast<int>(std::lround(r * n_bar / (p + (1.0 - p) * r))));
  n_full_ = (n_bar - (1.0 - p) * n_cheap_) / p;
}

absl::StatusOr<StepPlan> PlayoutCapBudget::PlanStep(
    const BudgetContext& context, RootSearch* search) {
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
