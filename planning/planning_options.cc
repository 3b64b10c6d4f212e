#include "planning/planning_options.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace ponder {
namespace {

constexpr struct {
  PlanningRule rule;
  const char* name;
} kRuleNames[] = {
    {PlanningRule::kFixed, "fixed"},
    {PlanningRule::kPaper, "paper"},
    {PlanningRule::kVisitCap, "visit_cap"},
    {PlanningRule::kKl, "kl"},
    {PlanningRule::kPcr, "pcr"},
    {PlanningRule::kGumbel, "gumbel"},
};

}  // namespace

const char* PlanningRuleName(PlanningRule rule) {
  for (const auto& entry : kRuleNames) {
    if (entry.rule == rule) return entry.name;
  }
  return "unknown";
}

bool AbslParseFlag(absl::string_view text, PlanningRule* rule,
                   std::string* error) {
  for (const auto& entry : kRuleNames) {
    if (text == entry.name) {
      *rule = entry.rule;
      return true;
    }
  }
  *error = "fixed, paper, visit_cap, kl, pcr or gumbel";
  return false;
}

std::string AbslUnparseFlag(PlanningRule rule) {
  return PlanningRuleName(rule);
}

absl::Status PlanningOptions::Validate() const {
  if (paper_max < paper_min) {
    return absl::InvalidArgumentError(absl::StrCat("--paper_max (", paper_max,
                                                   ") must be >= --paper_min (",
                                                   paper_min, ")"));
  }
  return absl::OkStatus();
}

int PlanningMaxTraces(const PlanningOptions& options, int n_bar) {
  switch (options.rule) {
    case PlanningRule::kPaper:
      return options.paper_base + options.paper_max;
    case PlanningRule::kVisitCap:
      return std::max(options.visit_cap_min, n_bar);
    case PlanningRule::kKl:
      return static_cast<int>(
          std::min(1e9, std::floor((1.0 + options.kl_bank) * n_bar)));
    default:
      return n_bar;
  }
}

}  // namespace ponder
