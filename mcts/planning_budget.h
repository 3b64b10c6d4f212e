// How many search traces to spend on each real step.
//
// The episode player asks its budget before every real step, so adaptive
// budgets (e.g. the original code's variance-based one) can be added as new
// subclasses without touching the search:
//
//   FixedBudget budget(/*n_mcts=*/8);
//   int traces = budget.TracesForStep({.total_real_steps = 120,
//                                      .episode_step = 3});  // 8
#ifndef PONDER_MCTS_PLANNING_BUDGET_H_
#define PONDER_MCTS_PLANNING_BUDGET_H_

#include <cstdint>

namespace ponder {

struct BudgetContext {
  int64_t total_real_steps =
      0;                 // real steps taken before this one, all episodes
  int episode_step = 0;  // index of this step within its episode
};

class PlanningBudget {
 public:
  virtual ~PlanningBudget() = default;
  // The number of new traces to run before the real step described by
  // `context`. The episode player refuses a value below 1.
  virtual int TracesForStep(const BudgetContext& context) = 0;
};

// The paper's budget: the same `n_mcts` traces at every step.
class FixedBudget final : public PlanningBudget {
 public:
  explicit FixedBudget(int n_mcts) : n_mcts_(n_mcts) {}
  int TracesForStep(const BudgetContext& context) override { return n_mcts_; }

 private:
  int n_mcts_;
};

}  // namespace ponder

#endif  // PONDER_MCTS_PLANNING_BUDGET_H_
