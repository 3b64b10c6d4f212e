#include "planning/mcts_root_search.h"

#include "absl/status/status.h"

namespace ponder {

absl::StatusOr<int> MctsRootSearch::Run(int n) {
  return Count(search_->Search(n, c_, should_stop_), n);
}

absl::StatusOr<int> MctsRootSearch::RunThrough(int action, int n) {
  return Count(search_->SearchThrough(action, n, c_, should_stop_), n);
}

absl::StatusOr<int> MctsRootSearch::Count(absl::StatusOr<int> ran, int n) {
  if (!ran.ok()) return ran.status();
  traces_ += *ran;
  stopped_ = stopped_ || *ran < n;
  return *ran;
}

std::vector<ActionStats> MctsRootSearch::RootStats() const {
  absl::StatusOr<std::vector<ActionStats>> stats = search_->ActionStatsAt({});
  // Only a terminal or unstarted root has none, and neither is searched.
  return stats.ok() ? *std::move(stats) : std::vector<ActionStats>();
}

}  // namespace ponder
