// The planning settings of a run: which rule decides each real step's traces
// and every rule's options.
//
// One field of ExperimentConfig (settings/experiment_config.h). The rule is
// a registered name (planning/planning_rules.h); each option's flag, help
// and range are its rule's registration (planning/rule_registration.h), from
// which the settings table makes one row each:
//
//   PlanningOptions options;
//   options.rule = "kl";
//   options.kl_pace = 0.2;
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<PlanningRule> rule,
//                           MakePlanningRule(options, /*n_mcts=*/16, 2));
#ifndef PONDER_PLANNING_PLANNING_OPTIONS_H_
#define PONDER_PLANNING_PLANNING_OPTIONS_H_

#include <string>

namespace ponder {

// pcr: planning/pcr_rule.h.
struct PcrOptions {
  double full_probability = 0.25;   // p; KataGo's 0.25
  double cheap_ratio = 1.0 / 6.0;   // n_cheap / n_full; KataGo's 100/600
  double cheap_value_weight = 1.0;  // KataGo trains the value on every step

  bool operator==(const PcrOptions&) const = default;
};

// gumbel: planning/gumbel_rule.h.
struct GumbelOptions {
  int considered_actions = 16;  // k before the caps; the paper's
  double c_visit = 50.0;        // the paper's
  double c_scale = 1.0;         // the paper's
  // The least spread Q is rescaled by, in units of the search's return
  // scale (planning/gumbel_rule.h); 0: the root's own spread, as Mctx.
  double spread_floor = 0.0;

  bool operator==(const GumbelOptions&) const = default;
};

struct PlanningOptions {
  std::string rule = "fixed";  // --planning: a registered rule's name

  // paper: planning/paper_rule.h. The defaults are those the original's
  // recorded RaceCar runs imply (about 20 traces per step).
  int paper_base = 16;
  int paper_min = 9;
  int paper_max = 64;

  // visit_cap: planning/visit_cap_rule.h.
  int visit_cap_min = 1;

  // kl: planning/kl_rule.h.
  double kl_threshold = 1e-3;
  double kl_pace = 0.1;
  double kl_bank = 2.0;

  PcrOptions pcr = {};
  GumbelOptions gumbel = {};

  bool operator==(const PlanningOptions&) const = default;
};

}  // namespace ponder

#endif  // PONDER_PLANNING_PLANNING_OPTIONS_H_
