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
    case PlanningRule::kPcr:
      // n_full = (n_bar - (1 - p) n_cheap) / p, rounded up.
      return static_cast<int>(
          std::min(1e9, std::ceil(n_bar / options.pcr.full_probability)));
    default:
      return n_bar;
  }
}

absl::Status PcrOptions::Validate() const {
  if (!(full_probability > 0.0 && full_probability <= 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("pcr: the full-search probability must be in (0, 1], got ",
                     full_probability));
  }
  if (!(cheap_ratio > 0.0 && cheap_ratio <= 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("pcr: the cheap/full trace ratio must be in (0, 1], got ",
                     cheap_ratio));
  }
  if (!(cheap_value_weight >= 0.0 && cheap_value_weight <= 1.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "pcr: the cheap searches' value weight must be in [0, 1], got ",
        cheap_value_weight));
  }
  return absl::OkStatus();
}

absl::Status GumbelOptions::Validate() const {
  if (considered_actions < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("gumbel: the considered actions must be >= 1, got ",
                     considered_actions));
  }
  if (!std::isfinite(c_visit) || c_visit < 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("gumbel: c_visit must be finite and >= 0, got ", c_visit));
  }
  if (!std::isfinite(c_scale) || c_scale <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("gumbel: c_scale must be finite and > 0, got ", c_scale));
  }
  return absl::OkStatus();
}

}  // namespace ponder
