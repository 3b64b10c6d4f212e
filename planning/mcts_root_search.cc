#include "planning/mcts_root_search.h"

#include "absl/status/status.h"

namespace ponder {

absl::StatusOr<int> MctsRootSearch::Run(int n) {
  absl::StatusOr<int> ran = search_->Search(n, c_, should_stop_);
  if (!ran.ok()) return ran.status();
  traces_ += *ran;
  stopped_ = stopped_ || *ran < n;
  return *ran;
}

absl::StatusOr<int> MctsRootSearch::RunThrough(int action, int n) {
  // The pcrgumbel branch adds the forced-root-action search to Mcts and
  // fills this in.
  return absl::UnimplementedError(
      "planning: RunThrough needs the forced-root-action search");
}

std::vector<ActionStats> MctsRootSearch::RootStats() const {
  absl::StatusOr<std::vector<ActionStats>> stats = search_->ActionStatsAt({});
  // Only a terminal or unstarted root has none, and neither is searched.
  return stats.ok() ? *std::move(stats) : std::vector<ActionStats>();
}

}  // namespace ponder
