// What a planning rule declares once, next to its code: its name, its
// options (flag, help, range, field of PlanningOptions) and its factory.
// The registry (planning/planning_rules.h) lists every registration; the
// settings table, the flags' help, --planning's syntax, `ponder sweep` and
// the learner's trace bound all read them from there.
//
//   const RuleRegistration& VisitCapRule::Registration() {
//     static const auto* registration = new RuleRegistration{
//         .name = "visit_cap",
//         .summary = "--n_mcts minus the visits the tree kept",
//         .options = {{"visit_cap_min", "--planning=visit_cap: ...",
//                      Field(&PlanningOptions::visit_cap_min, AtLeast(1))}},
//         .make = [](const PlanningOptions& options, int n_mcts) { ... }};
//     return *registration;
//   }
//
// A rule's options are checked (CheckRuleOptions) before its factory runs,
// so a factory may assume them in range.
#ifndef PONDER_PLANNING_RULE_REGISTRATION_H_
#define PONDER_PLANNING_RULE_REGISTRATION_H_

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "absl/status/status.h"
#include "common/requirement.h"
#include "planning/planning_options.h"
#include "planning/planning_rule.h"

namespace ponder {

// One option's place in PlanningOptions and its range.
template <typename T>
struct OptionField {
  std::function<T(const PlanningOptions&)> get;
  std::function<void(T, PlanningOptions*)> set;
  Requirement<T> range;
};

template <typename T>
OptionField<T> Field(T PlanningOptions::*member, Requirement<T> range) {
  return {
      [member](const PlanningOptions& options) { return options.*member; },
      [member](T value, PlanningOptions* options) { options->*member = value; },
      std::move(range)};
}

// An option of a rule's own options struct within PlanningOptions.
template <typename Part, typename T>
OptionField<T> Field(Part PlanningOptions::*part, T Part::*member,
                     Requirement<T> range) {
  return {[part, member](const PlanningOptions& options) {
            return options.*part.*member;
          },
          [part, member](T value, PlanningOptions* options) {
            options->*part.*member = value;
          },
          std::move(range)};
}

struct RuleOption {
  std::string name;  // its flag's, without the dashes
  std::string help;  // its flag's help
  std::variant<OptionField<int>, OptionField<double>> field;
};

struct RuleRegistration {
  std::string name;  // --planning's value
  // What the rule does, for --planning's help; empty if docs/planning.md
  // is the place to read it.
  std::string summary = {};
  std::vector<RuleOption> options = {};
  // False for a rule that sets its own traces and ignores --n_mcts: a sweep
  // runs it once per seed, not once per (n_mcts, seed).
  bool uses_n_mcts = true;
  // What its options require of each other beyond their ranges (the error
  // names the flags); unset if nothing.
  std::function<absl::Status(const PlanningOptions&)> check_together = {};
  // The most traces one step may run with a target mean of n_mcts; unset
  // means n_mcts.
  std::function<int(const PlanningOptions&, int n_mcts)> max_traces = {};
  // The rule for options in range and n_mcts >= 1.
  std::function<std::unique_ptr<PlanningRule>(const PlanningOptions&,
                                              int n_mcts)>
      make;
};

// The range check of `option` in `options`: InvalidArgument
// "--name must be RANGE (got 'VALUE')", the value as its flag prints it.
absl::Status CheckOption(const RuleOption& option,
                         const PlanningOptions& options);

// Every option of `rule` in range and check_together.
absl::Status CheckRuleOptions(const RuleRegistration& rule,
                              const PlanningOptions& options);

}  // namespace ponder

#endif  // PONDER_PLANNING_RULE_REGISTRATION_H_
