// The answer of a sweep's table in one sentence: how many traces per step to
// spend, the best budget with its interval, and which budgets are worse than
// it at 95% (the rows' statistics, sweepdir/sweep_statistics.h). `ponder
// sweep` and `ponder tune` print it under the table; results.md holds it.
//
//   std::printf("%s\n", Recommendation(rows).c_str());
//   // Recommendation: spend 6 to 24 traces per step; 12 is best (164.90,
//   // 95% interval 138.52 to 188.02), 1, 64 and 128 are worse at 95%.
#ifndef PONDER_SWEEPDIR_RECOMMENDATION_H_
#define PONDER_SWEEPDIR_RECOMMENDATION_H_

#include <string>
#include <vector>

#include "sweepdir/sweep_tables.h"

namespace ponder {

// For the rows of one rule that takes n_mcts (fixed, or an adaptive rule's
// target mean): the range of n_mcts that cannot be told apart from the best,
// the best, and the budgets worse at 95%, with those inside the range named.
// For rows of several rules: the best row, those tied with it and those
// worse, each named "rule n_mcts". A best row of fewer than
// kSeedsForFullCoverage seeds says how far its intervals can cover.
std::string Recommendation(const std::vector<BudgetRow>& rows);

}  // namespace ponder

#endif  // PONDER_SWEEPDIR_RECOMMENDATION_H_
