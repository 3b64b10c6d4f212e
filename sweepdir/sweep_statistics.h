// Paired bootstrap statistics of a sweep's budgets: the 95% interval of each
// budget's mean final performance over seeds, the mean paired difference to
// the best budget with its 95% interval, and whether a budget can be told
// apart from the best at 95%. Deterministic: every bootstrap draws from one
// fixed seed, so the same values give the same intervals on every machine.
//
//   std::vector<SeedValues> values = ...;  // per row: seed -> final value
//   std::vector<BudgetStatistics> stats = CompareWithBest(values, best);
//   if (!stats[i].tied_with_best) ...;  // row i is worse than the best
//
// Runs of two budgets with the same seed share their network's initial
// weights, every episode's start state and the seeds of their random
// streams, but not what those streams produce once the searches differ, so
// the pairing removes only the variance those shared draws cause
// (docs/sweep_directory.md, "Statistics"). The intervals are Hesterberg's
// expanded percentile intervals: the bootstrap percentiles at the tail
// probability Phi(-sqrt(n / (n - 1)) t_{n-1, 0.975}) instead of 2.5%, which
// widens them as a t interval is widened for n values. A bootstrap interval
// never leaves the range of the values, so with n seeds it covers the true
// mean with probability at most 1 - 2^(1-n) (75% at 3, 94% at 5, 97% at 6).
#ifndef PONDER_SWEEPDIR_SWEEP_STATISTICS_H_
#define PONDER_SWEEPDIR_SWEEP_STATISTICS_H_

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace ponder {

inline constexpr int kBootstrapResamples = 10000;
inline constexpr uint64_t kBootstrapSeed = 2020;
// Fewer seeds than this cannot give a 95% interval (above).
inline constexpr int kSeedsForFullCoverage = 6;

struct ConfidenceInterval {
  double low = 0.0;
  double high = 0.0;
  bool Contains(double value) const { return low <= value && value <= high; }
};

// One row's final performance per seed.
using SeedValues = std::map<int, double>;

struct BudgetStatistics {
  // Of the mean over seeds; none for fewer than two values.
  std::optional<ConfidenceInterval> mean_interval;
  // This row's mean minus the best's: over the seeds both have when they
  // share two or more (paired), else of the two means (unpaired). None when
  // neither is possible; 0 for the best itself.
  std::optional<double> difference_to_best;
  std::optional<ConfidenceInterval> difference_interval;
  int paired_seeds = 0;  // seeds the difference pairs; 0 if unpaired
  // The difference's interval holds 0, or there is no interval to say
  // otherwise; true for the best.
  bool tied_with_best = true;
};

// The expanded percentile interval of the mean of `values` (above); none
// for fewer than two.
std::optional<ConfidenceInterval> BootstrapMeanInterval(
    const std::vector<double>& values);

// The same for the difference of the means of two independent samples,
// mean(a) - mean(b), each resampled on its own; n is the smaller sample.
std::optional<ConfidenceInterval> BootstrapDifferenceInterval(
    const std::vector<double>& a, const std::vector<double>& b);

// Each row of `rows` against rows[best] (an index of rows).
std::vector<BudgetStatistics> CompareWithBest(
    const std::vector<SeedValues>& rows, size_t best);

// t_{df, 0.975}, the two-sided 95% quantile of Student's t; df >= 1.
double StudentT975(int degrees_of_freedom);

}  // namespace ponder

#endif  // PONDER_SWEEPDIR_SWEEP_STATISTICS_H_
