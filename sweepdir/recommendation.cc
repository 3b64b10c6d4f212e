#include "sweepdir/recommendation.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace ponder {
namespace {

// "1, 64 and 128".
std::string EnglishList(const std::vector<std::string>& items) {
  if (items.size() <= 1) return absl::StrJoin(items, "");
  return absl::StrCat(absl::StrJoin(items.begin(), items.end() - 1, ", "),
                      " and ", items.back());
}

std::string BestText(const BudgetRow& best, const std::string& label) {
  std::string text =
      absl::StrFormat("%s is best (%.2f", label, *best.mean_final);
  if (best.statistics.mean_interval.has_value()) {
    absl::StrAppendFormat(&text, ", 95%% interval %.2f to %.2f",
                          best.statistics.mean_interval->low,
                          best.statistics.mean_interval->high);
  }
  return absl::StrCat(text, ")");
}

// Intervals of n seeds cover at most 1 - 2^(1-n): said when below 95%
// (one seed has no interval at all).
std::string CoverageCaveat(const BudgetRow& best) {
  if (best.runs_with_final >= kSeedsForFullCoverage) return "";
  if (best.runs_with_final == 1) {
    return " With 1 seed there is no interval and nothing is told apart: "
           "run more seeds.";
  }
  return absl::StrFormat(
      " With %d seeds a bootstrap interval covers at most %.0f%%: more seeds "
      "would sharpen this.",
      best.runs_with_final,
      100.0 * (1.0 - std::pow(2.0, 1 - best.runs_with_final)));
}

// The recommendation of the rows of one combination of the extra axes.
std::string OneRecommendation(const std::vector<BudgetRow>& rows) {
  std::vector<const BudgetRow*> measured;
  const BudgetRow* best = nullptr;
  for (const BudgetRow& row : rows) {
    if (!row.mean_final.has_value()) continue;
    measured.push_back(&row);
    if (row.best) best = &row;
  }
  if (best == nullptr) {
    return "Recommendation: none, no run had episodes in its final window.";
  }
  const bool one_rule_by_n_mcts =
      std::all_of(measured.begin(), measured.end(), [&](const BudgetRow* row) {
        return row->planning == best->planning && row->n_mcts > 0;
      });
  std::vector<const BudgetRow*> tied;  // the best included
  std::vector<const BudgetRow*> worse;
  for (const BudgetRow* row : measured) {
    (row->statistics.tied_with_best ? tied : worse).push_back(row);
  }
  auto label = [&](const BudgetRow* row) {
    const std::string n = row->n_mcts > 0 ? absl::StrCat(row->n_mcts) : "own";
    return one_rule_by_n_mcts ? n : absl::StrCat(row->planning, " ", n);
  };
  auto labels = [&](const std::vector<const BudgetRow*>& of) {
    std::vector<std::string> names;
    for (const BudgetRow* row : of) names.push_back(label(row));
    return names;
  };
  const std::string worse_text =
      worse.empty()
          ? "none is worse at 95%"
          : absl::StrCat(EnglishList(labels(worse)),
                         worse.size() == 1 ? " is" : " are", " worse at 95%");
  if (!one_rule_by_n_mcts) {
    std::vector<const BudgetRow*> others;
    for (const BudgetRow* row : tied) {
      if (row != best) others.push_back(row);
    }
    const std::string tied_text =
        others.empty() ? "every other row can be told apart from it at 95%"
                       : absl::StrCat(EnglishList(labels(others)),
                                      " cannot be told apart from it at 95%");
    return absl::StrCat("Recommendation: ", BestText(*best, label(best)), "; ",
                        tied_text, "; ", worse_text, ".",
                        CoverageCaveat(*best));
  }
  int low = best->n_mcts;
  int high = best->n_mcts;
  for (const BudgetRow* row : tied) {
    low = std::min(low, row->n_mcts);
    high = std::max(high, row->n_mcts);
  }
  std::vector<std::string> inside;
  for (const BudgetRow* row : worse) {
    if (low < row->n_mcts && row->n_mcts < high) inside.push_back(label(row));
  }
  const std::string rule =
      best->planning == kFixedPlanning
          ? "spend "
          : absl::StrCat("with --planning=", best->planning,
                         ", aim at a mean of ");
  const std::string range =
      low == high ? absl::StrCat(low, " traces per step")
                  : absl::StrCat(low, " to ", high, " traces per step");
  return absl::StrCat(
      "Recommendation: ", rule, range,
      inside.empty() ? "" : absl::StrCat(" (except ", EnglishList(inside), ")"),
      "; ", BestText(*best, label(best)), ", ", worse_text, ".",
      CoverageCaveat(*best));
}

}  // namespace

std::string Recommendation(const std::vector<BudgetRow>& rows) {
  // With extra axes, each combination of their values is a sweep of its own.
  std::vector<SweepSettings> combinations;
  for (const BudgetRow& row : rows) {
    if (std::find(combinations.begin(), combinations.end(), row.axes) ==
        combinations.end()) {
      combinations.push_back(row.axes);
    }
  }
  if (combinations.size() <= 1) return OneRecommendation(rows);
  std::vector<std::string> lines;
  for (const SweepSettings& axes : combinations) {
    std::vector<BudgetRow> members;
    for (const BudgetRow& row : rows) {
      if (row.axes == axes) members.push_back(row);
    }
    std::vector<std::string> values;
    for (const auto& [name, value] : axes) {
      values.push_back(absl::StrCat("--", name, "=", value));
    }
    lines.push_back(absl::StrCat("`", absl::StrJoin(values, " "),
                                 "`: ", OneRecommendation(members)));
  }
  return absl::StrJoin(lines, "\n\n");
}

}  // namespace ponder
