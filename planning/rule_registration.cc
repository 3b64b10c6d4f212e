#include "planning/rule_registration.h"

#include "absl/strings/str_cat.h"
#include "common/shortest_decimal.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

// As the option's flag prints it (settings/experiment_settings.h).
std::string Text(int value) { return absl::StrCat(value); }
std::string Text(double value) { return ShortestDecimal(value); }

}  // namespace

absl::Status CheckOption(const RuleOption& option,
                         const PlanningOptions& options) {
  return std::visit(
      [&](const auto& field) -> absl::Status {
        const auto value = field.get(options);
        if (field.range.met(value)) return absl::OkStatus();
        return absl::InvalidArgumentError(
            absl::StrCat("--", option.name, " must be ", field.range.text,
                         " (got '", Text(value), "')"));
      },
      option.field);
}

absl::Status CheckRuleOptions(const RuleRegistration& rule,
                              const PlanningOptions& options) {
  for (const RuleOption& option : rule.options) {
    PONDER_RETURN_IF_ERROR(CheckOption(option, options));
  }
  if (rule.check_together) return rule.check_together(options);
  return absl::OkStatus();
}

}  // namespace ponder
