// The original code's adaptive rule (`--planning=paper`), exactly.
//
// Every step runs `base` traces; ratio = the population variance of their
// raw root returns / the running mean of that variance over the run's steps
// (1.0 before the first step; each step's variance joins the mean after its
// ratio is computed); N = max(min, min(ceil(1.5 min ratio), max)), and if
// N > min the step runs N more. Uncertain steps (early in an episode, where
// returns spread) get more. With no variance seen yet (a running mean of 0)
// the ratio is 0, or infinite for a positive variance.
//
//   PaperRule rule(/*base=*/16, /*min=*/9, /*max=*/64);
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, rule.PlanStep(context, &search));
//
// The rule sets its own traces and ignores n_mcts. Its options are
// --paper_base, --paper_min and --paper_max (>= --paper_min). State() is
// {running mean, steps in it}.
#ifndef PONDER_PLANNING_PAPER_RULE_H_
#define PONDER_PLANNING_PAPER_RULE_H_

#include <cstdint>
#include <vector>

#include "planning/planning_rule.h"
#include "planning/rule_registration.h"

namespace ponder {

class PaperRule final : public PlanningRule {
 public:
  static const RuleRegistration& Registration();

  PaperRule(int base, int min, int max) : base_(base), min_(min), max_(max) {}

  absl::StatusOr<StepPlan> PlanStep(const StepContext& context,
                                    RootSearch* search) override;
  std::vector<double> State() const override;
  absl::Status Restore(absl::Span<const double> state) override;

 private:
  int base_;
  int min_;
  int max_;
  double running_variance_ = 1.0;
  int64_t steps_ = 0;
};

}  // namespace ponder

#endif  // PONDER_PLANNING_PAPER_RULE_H_
