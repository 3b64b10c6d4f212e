// A RootSearch over a real Mcts for the planning rules' tests, recording the
// chunks a rule asks for. Minimal on purpose: the episode player's adapter
// (planning/mcts_root_search.h) replaces it once both exist.
//
//   Mcts mcts(MctsOptions(), &model, &evaluator, /*seed=*/1);
//   ASSERT_TRUE(mcts.StartEpisode(model.Save()).ok());
//   TestRootSearch search(&mcts, &evaluator);  // one real step
//   absl::StatusOr<StepPlan> plan = rule.PlanStep({}, &search);
//   search.calls();  // {action or -1, traces} per Run / RunThrough
//
// step_returns() is empty: the rules tested here do not read it.
#ifndef PONDER_TESTS_PLANNING_TEST_ROOT_SEARCH_H_
#define PONDER_TESTS_PLANNING_TEST_ROOT_SEARCH_H_

#include <utility>
#include <vector>

#include "mcts/mcts.h"
#include "net/evaluator.h"
#include "planning/planning_budget.h"

namespace ponder {

class TestRootSearch final : public RootSearch {
 public:
  struct Call {
    int action = -1;  // -1: Run
    int traces = 0;
  };

  // The step begins now; `c` is the exploration constant of every trace.
  TestRootSearch(Mcts* mcts, Evaluator* evaluator, double c = 1.0)
      : mcts_(mcts),
        evaluator_(evaluator),
        c_(c),
        reused_visits_(mcts->root_visits()) {}

  int num_actions() const override { return evaluator_->num_actions(); }
  absl::StatusOr<int> Run(int n) override { return Chunk(-1, n); }
  absl::StatusOr<int> RunThrough(int action, int n) override {
    return Chunk(action, n);
  }
  bool stopped() const override { return false; }
  int traces() const override { return traces_; }
  int reused_visits() const override { return reused_visits_; }
  std::vector<ActionStats> RootStats() const override {
    return mcts_->ActionStatsAt({}).value();
  }
  float root_value() const override {
    std::vector<float> priors(evaluator_->num_actions());
    float value = 0.0f;
    evaluator_->Evaluate(mcts_->RootObservation(), 1, absl::MakeSpan(priors),
                         absl::MakeSpan(&value, 1));
    return value;
  }
  absl::Span<const double> step_returns() const override { return {}; }

  const std::vector<Call>& calls() const { return calls_; }

 private:
  absl::StatusOr<int> Chunk(int action, int n) {
    calls_.push_back({action, n});
    auto never = [] { return false; };
    absl::StatusOr<int> ran = action < 0
                                  ? mcts_->Search(n, c_, never)
                                  : mcts_->SearchThrough(action, n, c_, never);
    if (ran.ok()) traces_ += *ran;
    return ran;
  }

  Mcts* mcts_;
  Evaluator* evaluator_;
  double c_;
  int reused_visits_;
  int traces_ = 0;
  std::vector<Call> calls_;
};

}  // namespace ponder

#endif  // PONDER_TESTS_PLANNING_TEST_ROOT_SEARCH_H_
