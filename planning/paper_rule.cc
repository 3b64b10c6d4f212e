#include "planning/paper_rule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace ponder {

const RuleRegistration& PaperRule::Registration() {
  static const auto* const registration = new RuleRegistration{
      .name = "paper",
      .summary = "the original's variance rule",
      .options =
          {{"paper_base",
            "--planning=paper: traces every step runs before the rule looks "
            "at their returns' variance.",
            Field(&PlanningOptions::paper_base, AtLeast(1))},
           {"paper_min",
            "--planning=paper: N_min; more traces are run only if the rule "
            "asks for more than this.",
            Field(&PlanningOptions::paper_min, AtLeast(1))},
           {"paper_max",
            "--planning=paper: N_max, the most traces run after the first "
            "--paper_base.",
            Field(&PlanningOptions::paper_max, AtLeast(1))}},
      .uses_n_mcts = false,
      .check_together = [](const PlanningOptions& options) -> absl::Status {
        if (options.paper_max >= options.paper_min) return absl::OkStatus();
        return absl::InvalidArgumentError(
            absl::StrCat("--paper_max (", options.paper_max,
                         ") must be >= --paper_min (", options.paper_min, ")"));
      },
      .max_traces = [](const PlanningOptions& options,
                       int) { return options.paper_base + options.paper_max; },
      .make =
          [](const PlanningOptions& options, int) {
            return std::make_unique<PaperRule>(
                options.paper_base, options.paper_min, options.paper_max);
          }};
  return *registration;
}

absl::StatusOr<StepPlan> PaperRule::PlanStep(const StepContext& context,
                                             RootSearch* search) {
  PONDER_RETURN_IF_ERROR(search->Run(base_).status());
  if (search->stopped()) return StepPlan();
  const absl::Span<const double> returns =
      search->step_returns().subspan(0, base_);
  double mean = 0.0;
  for (double r : returns) mean += r;
  mean /= static_cast<double>(returns.size());
  double variance = 0.0;
  for (double r : returns) variance += (r - mean) * (r - mean);
  variance /= static_cast<double>(returns.size());

  double ratio = 0.0;
  if (running_variance_ > 0.0) {
    ratio = variance / running_variance_;
  } else if (variance > 0.0) {
    ratio = std::numeric_limits<double>::infinity();
  }
  ++steps_;
  running_variance_ = steps_ == 1
                          ? variance
                          : running_variance_ + (variance - running_variance_) /
                                                    static_cast<double>(steps_);
  const double wanted = std::ceil(1.5 * min_ * ratio);
  const int more =
      static_cast<int>(std::max<double>(min_, std::min<double>(wanted, max_)));
  if (more > min_) PONDER_RETURN_IF_ERROR(search->Run(more).status());
  return StepPlan();
}

std::vector<double> PaperRule::State() const {
  return {running_variance_, static_cast<double>(steps_)};
}

absl::Status PaperRule::Restore(absl::Span<const double> state) {
  if (state.size() != 2 || !std::isfinite(state[0]) || state[0] < 0.0 ||
      !(state[1] >= 0.0) || state[1] > 9e15 ||
      state[1] != std::floor(state[1])) {
    return absl::InvalidArgumentError(
        "planning: the paper rule's state must be {running variance >= 0, "
        "a step count}");
  }
  running_variance_ = state[0];
  steps_ = static_cast<int64_t>(state[1]);
  return absl::OkStatus();
}

}  // namespace ponder
