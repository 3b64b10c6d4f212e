// Which planning rule decides each real step's traces, and its settings.
//
// One field of ExperimentConfig (common/experiment_config.h); each field
// below is one setting of common/experiment_settings.cc (the flag named in
// its comment), whose row checks its own range. Validate() checks what the
// settings require of each other. The rules themselves are in
// planning/planning_rules.h:
//
//   PlanningOptions options;
//   options.rule = PlanningRule::kKl;
//   PONDER_RETURN_IF_ERROR(options.Validate());
//   int most = PlanningMaxTraces(options, /*n_bar=*/16);
#ifndef PONDER_PLANNING_PLANNING_OPTIONS_H_
#define PONDER_PLANNING_PLANNING_OPTIONS_H_

#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace ponder {

// fixed: n_mcts traces every step (the paper's experiments). paper: the
// original code's variance rule. visit_cap: n_mcts minus the visits the
// re-rooted tree kept. kl: stop when the root's visit distribution stops
// moving, paced to a mean of n_mcts. pcr: playout-cap randomisation
// (planning/playout_cap.h). gumbel: Gumbel root search with the completed-Q
// policy target (planning/gumbel_root.h).
enum class PlanningRule { kFixed, kPaper, kVisitCap, kKl, kPcr, kGumbel };
const char* PlanningRuleName(PlanningRule rule);
// Flag syntax (absl/flags/marshalling.h): the names above.
bool AbslParseFlag(absl::string_view text, PlanningRule* rule,
                   std::string* error);
std::string AbslUnparseFlag(PlanningRule rule);

// pcr: planning/playout_cap.h.
struct PcrOptions {
  double full_probability = 0.25;   // p, in (0, 1]; KataGo's 0.25
  double cheap_ratio = 1.0 / 6.0;   // n_cheap / n_full, in (0, 1]; 100/600
  double cheap_value_weight = 1.0;  // in [0, 1]; KataGo trains the value

  absl::Status Validate() const;
  bool operator==(const PcrOptions&) const = default;
};

// gumbel: planning/gumbel_root.h.
struct GumbelOptions {
  int considered_actions = 16;  // k before the caps above, >= 1; the paper's
  double c_visit = 50.0;        // the paper's, >= 0
  double c_scale = 1.0;         // the paper's, > 0

  absl::Status Validate() const;
  bool operator==(const GumbelOptions&) const = default;
};

struct PlanningOptions {
  PlanningRule rule = PlanningRule::kFixed;  // --planning

  // paper: run paper_base traces; ratio = the population variance of their
  // returns / its running mean over the run's steps; then
  // N = max(paper_min, min(ceil(1.5 paper_min ratio), paper_max)) more if
  // N > paper_min. The defaults are those the original's recorded RaceCar
  // runs imply (about 20 traces per step).
  int paper_base = 16;  // --paper_base, >= 1
  int paper_min = 9;    // --paper_min, >= 1
  int paper_max = 64;   // --paper_max, >= paper_min

  // visit_cap: max(visit_cap_min, n_mcts - visits kept) new traces.
  int visit_cap_min = 1;  // --visit_cap_min, >= 1

  // kl: after |A| + 1 traces, every |A| traces, stop once KL(old || new) of
  // the root's visit distributions per trace is below the threshold. The
  // threshold starts at kl_threshold and moves in log space by kl_pace times
  // the step's relative excess over n_mcts; a step may spend n_mcts plus the
  // traces earlier steps saved, banked up to kl_bank * n_mcts, so no step
  // runs more than (1 + kl_bank) * n_mcts (planning/kl_rule.h).
  double kl_threshold = 1e-3;  // --kl_threshold, > 0
  double kl_pace = 0.1;        // --kl_pace, > 0
  double kl_bank = 2.0;        // --kl_bank, >= 0

  PcrOptions pcr;        // --pcr_*
  GumbelOptions gumbel;  // --gumbel_*

  // What the settings require of each other (their own ranges are the
  // settings table's); the error names the flags.
  absl::Status Validate() const;

  bool operator==(const PlanningOptions&) const = default;
};

// The most traces one real step may run under `options` with a target mean
// of `n_bar`: what a learner accepts from an actor.
int PlanningMaxTraces(const PlanningOptions& options, int n_bar);

}  // namespace ponder

#endif  // PONDER_PLANNING_PLANNING_OPTIONS_H_
