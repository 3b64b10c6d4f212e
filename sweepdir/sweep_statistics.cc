#include "sweepdir/sweep_statistics.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace ponder {
namespace {

constexpr double kNormal975 = 1.959963984540054;

// mt19937_64's output is fixed by the standard; std::uniform_int_distribution
// is not, so indices are drawn by modulo (its bias, n / 2^64, is nil here).
size_t DrawIndex(std::mt19937_64& rng, size_t n) {
  return static_cast<size_t>(rng() % n);
}

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double value : values) sum += value;
  return sum / values.size();
}

double ResampledMean(const std::vector<double>& values, std::mt19937_64& rng) {
  double sum = 0.0;
  for (size_t i = 0; i < values.size(); ++i) {
    sum += values[DrawIndex(rng, values.size())];
  }
  return sum / values.size();
}

// The `p` quantile of sorted `values`, linear between order statistics
// (R's type 7).
double Quantile(const std::vector<double>& sorted, double p) {
  const double h = (sorted.size() - 1) * p;
  const size_t below = static_cast<size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) return sorted.back();
  return sorted[below] + (h - below) * (sorted[below + 1] - sorted[below]);
}

// The expanded percentile interval of a bootstrap distribution of a
// statistic of n values.
ConfidenceInterval ExpandedPercentile(std::vector<double> resampled, size_t n) {
  std::sort(resampled.begin(), resampled.end());
  const double z = std::sqrt(static_cast<double>(n) / (n - 1)) *
                   StudentT975(static_cast<int>(n) - 1);
  const double tail = 0.5 * std::erfc(z / std::sqrt(2.0));  // Phi(-z)
  return {Quantile(resampled, tail), Quantile(resampled, 1.0 - tail)};
}

}  // namespace

double StudentT975(int degrees_of_freedom) {
  static constexpr double kTable[] = {
      12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836,
      2.446911851,  2.364624252, 2.306004135, 2.262157163, 2.228138852,
      2.200985160,  2.178812830, 2.160368656, 2.144786688, 2.131449546,
      2.119905299,  2.109815578, 2.100922040, 2.093024054, 2.085963447,
      2.079613845,  2.073873068, 2.068657610, 2.063898562, 2.059538553,
      2.055529439,  2.051830516, 2.048407142, 2.045229642, 2.042272456};
  constexpr int kTabulated = sizeof(kTable) / sizeof(kTable[0]);
  if (degrees_of_freedom <= kTabulated) {
    return kTable[std::max(degrees_of_freedom, 1) - 1];
  }
  // Cornish-Fisher expansion in 1/df: within 2e-6 of the quantile from 31 on.
  const double z = kNormal975;
  const double v = degrees_of_freedom;
  const double z3 = z * z * z;
  const double z5 = z3 * z * z;
  const double z7 = z5 * z * z;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v);
}

std::optional<ConfidenceInterval> BootstrapMeanInterval(
    const std::vector<double>& values) {
  if (values.size() < 2) return std::nullopt;
  std::mt19937_64 rng(kBootstrapSeed);
  std::vector<double> means(kBootstrapResamples);
  for (double& mean : means) mean = ResampledMean(values, rng);
  return ExpandedPercentile(std::move(means), values.size());
}

std::optional<ConfidenceInterval> BootstrapDifferenceInterval(
    const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  std::mt19937_64 rng(kBootstrapSeed);
  std::vector<double> differences(kBootstrapResamples);
  for (double& difference : differences) {
    difference = ResampledMean(a, rng);
    difference -= ResampledMean(b, rng);
  }
  return ExpandedPercentile(std::move(differences),
                            std::min(a.size(), b.size()));
}

std::vector<BudgetStatistics> CompareWithBest(
    const std::vector<SeedValues>& rows, size_t best) {
  auto values_of = [](const SeedValues& row) {
    std::vector<double> values;
    for (const auto& [seed, value] : row) values.push_back(value);
    return values;
  };
  const std::vector<double> best_values = values_of(rows[best]);
  std::vector<BudgetStatistics> statistics(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    BudgetStatistics& stats = statistics[i];
    const std::vector<double> values = values_of(rows[i]);
    stats.mean_interval = BootstrapMeanInterval(values);
    if (i == best) {
      stats.difference_to_best = 0.0;
      stats.paired_seeds = static_cast<int>(values.size());
      continue;
    }
    std::vector<double> paired;
    for (const auto& [seed, value] : rows[i]) {
      auto other = rows[best].find(seed);
      if (other != rows[best].end()) paired.push_back(value - other->second);
    }
    if (paired.size() >= 2) {
      stats.paired_seeds = static_cast<int>(paired.size());
      stats.difference_to_best = Mean(paired);
      stats.difference_interval = BootstrapMeanInterval(paired);
    } else if (!values.empty() && !best_values.empty()) {
      stats.difference_to_best = Mean(values) - Mean(best_values);
      stats.difference_interval =
          BootstrapDifferenceInterval(values, best_values);
    }
    if (stats.difference_interval.has_value()) {
      stats.tied_with_best = stats.difference_interval->Contains(0.0);
    }
  }
  return statistics;
}

}  // namespace ponder
