// A RootSearch whose traces follow a script, for exact checks of what a
// planning rule runs and where it stops.
//
//   ScriptedSearch search(/*num_actions=*/2, {{0, 1.0}, {1, -1.0}});
//   search.Run(2);  // trace 0 visits action 0 and returns 1.0, ...
//
// Past the script's end every trace repeats its last entry. stop_after
// makes Run stop (as a deadline would) once that many traces ran.
#ifndef PONDER_TESTS_PLANNING_SCRIPTED_SEARCH_H_
#define PONDER_TESTS_PLANNING_SCRIPTED_SEARCH_H_

#include <algorithm>
#include <utility>
#include <vector>

#include "planning/planning_rule.h"

namespace ponder {

struct ScriptedTrace {
  int action = 0;
  double root_return = 0.0;
};

class ScriptedSearch final : public RootSearch {
 public:
  ScriptedSearch(int num_actions, std::vector<ScriptedTrace> script,
                 int reused = 0, int stop_after = 1 << 30)
      : script_(std::move(script)),
        stats_(num_actions),
        reused_(reused),
        stop_after_(stop_after) {}

  int num_actions() const override { return static_cast<int>(stats_.size()); }
  absl::StatusOr<int> Run(int n) override {
    const int ran = std::max(0, std::min(n, stop_after_ - traces_));
    for (int i = 0; i < ran; ++i) {
      const ScriptedTrace& trace =
          script_[std::min<size_t>(traces_ + i, script_.size() - 1)];
      ++stats_[trace.action].visits;
      stats_[trace.action].expanded = true;
      returns_.push_back(trace.root_return);
    }
    traces_ += ran;
    runs_.push_back(n);
    stopped_ = stopped_ || ran < n;
    return ran;
  }
  absl::StatusOr<int> RunThrough(int action, int n) override {
    return absl::UnimplementedError("scripted");
  }
  bool stopped() const override { return stopped_; }
  int traces() const override { return traces_; }
  int reused_visits() const override { return reused_; }
  std::vector<ActionStats> RootStats() const override { return stats_; }
  float root_value() const override { return 0.0f; }
  double return_scale() const override { return 1.0; }
  absl::Span<const double> step_returns() const override { return returns_; }

  // The n of every Run call, in order.
  const std::vector<int>& runs() const { return runs_; }

 private:
  std::vector<ScriptedTrace> script_;
  std::vector<ActionStats> stats_;
  std::vector<double> returns_;
  std::vector<int> runs_;
  int reused_;
  int stop_after_;
  int traces_ = 0;
  bool stopped_ = false;
};

}  // namespace ponder

#endif  // PONDER_TESTS_PLANNING_SCRIPTED_SEARCH_H_
