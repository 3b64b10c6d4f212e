// The episode player's RootSearch: one real step's search in an Mcts tree.
//
// It runs a rule's traces with the step's exploration constant, stops when
// the run's should_stop says so, and counts what ran:
//
//   MctsRootSearch root(&mcts, /*c=*/0.8, should_stop);
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, rule->PlanStep(context, &root));
//   if (root.stopped()) ...  // the step is abandoned
//   int traces = root.traces();
//
// One per step: the Mcts must have been started or advanced to the step's
// root, and outlive the adapter, as must should_stop.
#ifndef PONDER_PLANNING_MCTS_ROOT_SEARCH_H_
#define PONDER_PLANNING_MCTS_ROOT_SEARCH_H_

#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "mcts/mcts.h"
#include "planning/planning_rule.h"

namespace ponder {

class MctsRootSearch final : public RootSearch {
 public:
  MctsRootSearch(Mcts* search, double c, absl::FunctionRef<bool()> should_stop)
      : search_(search), c_(c), should_stop_(should_stop) {}

  int num_actions() const override { return search_->num_actions(); }
  absl::StatusOr<int> Run(int n) override;
  absl::StatusOr<int> RunThrough(int action, int n) override;
  bool stopped() const override { return stopped_; }

  int traces() const override { return traces_; }
  int reused_visits() const override { return search_->reused_visits(); }
  std::vector<ActionStats> RootStats() const override;
  float root_value() const override { return search_->root_value(); }
  double return_scale() const override {
    return search_->normalization().sigma;
  }
  absl::Span<const double> step_returns() const override {
    return search_->step_returns();
  }

 private:
  // Adds what a search ran to this step's traces; fewer than `n` is a stop.
  absl::StatusOr<int> Count(absl::StatusOr<int> ran, int n);

  Mcts* search_;
  double c_;
  absl::FunctionRef<bool()> should_stop_;
  int traces_ = 0;
  bool stopped_ = false;
};

}  // namespace ponder

#endif  // PONDER_PLANNING_MCTS_ROOT_SEARCH_H_
