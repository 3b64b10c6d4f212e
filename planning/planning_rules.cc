#include "planning/planning_rules.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "planning/gumbel_root.h"
#include "planning/kl_rule.h"
#include "planning/paper_rule.h"
#include "planning/playout_cap.h"
#include "planning/visit_cap_rule.h"

namespace ponder {
namespace {

// The ranges the settings table checks, again: a caller may build options
// in code.
absl::Status CheckRanges(const PlanningOptions& o, int n_bar, int num_actions) {
  const auto bad = [](const char* flag, const auto& value, const char* need) {
    return absl::InvalidArgumentError(
        absl::StrCat("--", flag, " must be ", need, " (got ", value, ")"));
  };
  if (n_bar < 1) return bad("n_mcts", n_bar, ">= 1");
  if (num_actions < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("planning: a task of ", num_actions, " actions"));
  }
  if (o.paper_base < 1) return bad("paper_base", o.paper_base, ">= 1");
  if (o.paper_min < 1) return bad("paper_min", o.paper_min, ">= 1");
  if (o.visit_cap_min < 1) return bad("visit_cap_min", o.visit_cap_min, ">= 1");
  if (!std::isfinite(o.kl_threshold) || o.kl_threshold <= 0.0) {
    return bad("kl_threshold", o.kl_threshold, "finite and > 0");
  }
  if (!std::isfinite(o.kl_pace) || o.kl_pace <= 0.0) {
    return bad("kl_pace", o.kl_pace, "finite and > 0");
  }
  if (!std::isfinite(o.kl_bank) || o.kl_bank < 0.0) {
    return bad("kl_bank", o.kl_bank, "finite and >= 0");
  }
  return o.Validate();
}

}  // namespace

absl::StatusOr<std::unique_ptr<PlanningBudget>> MakePlanningBudget(
    const PlanningOptions& options, int n_bar, int num_actions) {
  PONDER_RETURN_IF_ERROR(CheckRanges(options, n_bar, num_actions));
  switch (options.rule) {
    case PlanningRule::kFixed:
      return std::make_unique<FixedBudget>(n_bar);
    case PlanningRule::kPaper:
      return std::make_unique<PaperRule>(options.paper_base, options.paper_min,
                                         options.paper_max);
    case PlanningRule::kVisitCap:
      return std::make_unique<VisitCapRule>(n_bar, options.visit_cap_min);
    case PlanningRule::kKl:
      return std::make_unique<KlRule>(n_bar, options);
    case PlanningRule::kPcr:
      return PlayoutCapBudget::Create(options.pcr, n_bar);
    case PlanningRule::kGumbel:
      return GumbelBudget::Create(options.gumbel, n_bar);
  }
  return absl::InvalidArgumentError("planning: an unknown rule");
}

}  // namespace ponder
