// The episode player's RootSearch over a real Mcts (planning/
// mcts_root_search.h), recording the chunks a rule asks for, for exact
// checks of how a rule spends its traces.
//
//   RecordingSearch search(&mcts);  // one real step, c = 1, never stopped
//   absl::StatusOr<StepPlan> plan = rule.PlanStep({}, &search);
//   search.calls();  // {action or -1, traces} per Run / RunThrough
#ifndef PONDER_TESTS_PLANNING_RECORDING_SEARCH_H_
#define PONDER_TESTS_PLANNING_RECORDING_SEARCH_H_

#include <vector>

#include "mcts/mcts.h"
#include "planning/mcts_root_search.h"
#include "planning/planning_rule.h"

namespace ponder {

class RecordingSearch final : public RootSearch {
 public:
  struct Call {
    int action = -1;  // -1: Run
    int traces = 0;
  };

  explicit RecordingSearch(Mcts* mcts, double c = 1.0)
      : search_(mcts, c, Never) {}

  int num_actions() const override { return search_.num_actions(); }
  absl::StatusOr<int> Run(int n) override {
    calls_.push_back({-1, n});
    return search_.Run(n);
  }
  absl::StatusOr<int> RunThrough(int action, int n) override {
    calls_.push_back({action, n});
    return search_.RunThrough(action, n);
  }
  bool stopped() const override { return search_.stopped(); }
  int traces() const override { return search_.traces(); }
  int reused_visits() const override { return search_.reused_visits(); }
  std::vector<ActionStats> RootStats() const override {
    return search_.RootStats();
  }
  float root_value() const override { return search_.root_value(); }
  double return_scale() const override { return search_.return_scale(); }
  absl::Span<const double> step_returns() const override {
    return search_.step_returns();
  }

  const std::vector<Call>& calls() const { return calls_; }

 private:
  static bool Never() { return false; }

  MctsRootSearch search_;
  std::vector<Call> calls_;
};

}  // namespace ponder

#endif  // PONDER_TESTS_PLANNING_RECORDING_SEARCH_H_
