#include "experiment/tuner.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "experiment/sweep_report.h"
#include "planning/planning_rules.h"

namespace ponder {
namespace {

// "seeds 1-5", "seed 1".
std::string SeedRange(int seeds) {
  return seeds == 1 ? std::string("seed 1") : absl::StrCat("seeds 1-", seeds);
}

std::string Join(const std::vector<int>& values) {
  return values.empty() ? std::string("none") : absl::StrJoin(values, ", ");
}

}  // namespace

std::optional<int> NiceMidpoint(int low, int high) {
  const double middle = 0.5 * (std::log(low) + std::log(high));
  std::optional<int> closest;
  double closest_distance = 0.0;
  // 2^k and 3 x 2^k in ascending order, so the first of equals is smaller.
  for (int power = 1; power < high; power *= 2) {
    for (int nice : {power, 3 * power}) {
      if (nice <= low || nice >= high) continue;
      const double distance = std::abs(std::log(nice) - middle);
      if (!closest.has_value() || distance < closest_distance ||
          (distance == closest_distance && nice < *closest)) {
        closest = nice;
        closest_distance = distance;
      }
    }
  }
  return closest;
}

absl::StatusOr<Tuner> Tuner::Make(TuneSettings settings) {
  const RuleRegistration* rule = FindPlanningRule(settings.planning);
  if (rule == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat("--planning=", settings.planning, ": no such rule (",
                     absl::StrJoin(PlanningRuleNames(), ", "), ")"));
  }
  if (!rule->uses_n_mcts) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--planning=", settings.planning,
        " sets its own traces per step: it has no n_mcts to tune"));
  }
  const std::vector<int>& grid = settings.coarse_grid;
  if (grid.empty() || !std::is_sorted(grid.begin(), grid.end()) ||
      std::adjacent_find(grid.begin(), grid.end()) != grid.end() ||
      grid.front() < 1 || grid.back() > kTuneMaxNmcts) {
    return absl::InvalidArgumentError(
        absl::StrCat("--n_mcts must list distinct values from 1 to ",
                     kTuneMaxNmcts, " in ascending order, got ", Join(grid)));
  }
  if (settings.first_seeds < 2) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--first_seeds must be at least 2 (an interval needs two seeds), got ",
        settings.first_seeds));
  }
  if (settings.max_seeds < settings.first_seeds) {
    return absl::InvalidArgumentError(
        absl::StrCat("--max_seeds must be at least --first_seeds (",
                     settings.first_seeds, "), got ", settings.max_seeds));
  }
  if (settings.max_runs < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--max_runs must be at least 1, got ", settings.max_runs));
  }
  Tuner tuner(std::move(settings));
  int left = tuner.settings_.max_runs;
  std::vector<int> asked;
  for (int n : tuner.settings_.coarse_grid) {
    const int seeds = std::min(left, tuner.settings_.first_seeds);
    if (seeds == 0) break;
    tuner.seeds_[n] = seeds;
    left -= seeds;
    asked.push_back(n);
  }
  tuner.rounds_.push_back(absl::StrCat("Round 1: the coarse grid, n_mcts ",
                                       Join(asked), " with ",
                                       SeedRange(tuner.settings_.first_seeds),
                                       " (", tuner.RunsAsked(), " runs)."));
  return tuner;
}

std::vector<SweepRun> Tuner::Runs() const {
  std::vector<SweepRun> runs;
  for (const auto& [n, seeds] : seeds_) {
    for (int seed = 1; seed <= seeds; ++seed) {
      runs.push_back(
          {.n_mcts = n, .seed = seed, .planning = settings_.planning});
    }
  }
  return runs;
}

std::vector<int> Tuner::Grid() const {
  std::vector<int> grid;
  for (const auto& [n, seeds] : seeds_) grid.push_back(n);
  return grid;
}

int Tuner::MostSeeds() const {
  int most = 0;
  for (const auto& [n, seeds] : seeds_) most = std::max(most, seeds);
  return most;
}

int Tuner::RunsAsked() const {
  int runs = 0;
  for (const auto& [n, seeds] : seeds_) runs += seeds;
  return runs;
}

bool Tuner::Advance(const std::vector<RunRecord>& finished) {
  std::vector<RunRecord> mine;
  for (const RunRecord& record : finished) {
    auto asked = seeds_.find(record.run.n_mcts);
    if (record.run.planning == settings_.planning && asked != seeds_.end() &&
        record.run.seed <= asked->second) {
      mine.push_back(record);
    }
  }
  rows_ = AggregateByBudget(mine);
  const BudgetRow* best = nullptr;
  std::vector<const BudgetRow*> tied;
  std::vector<int> tied_n;
  std::vector<int> worse_n;
  for (const BudgetRow& row : rows_) {
    if (row.best) best = &row;
    if (row.mean_final.has_value() && row.statistics.tied_with_best) {
      tied.push_back(&row);
      tied_n.push_back(row.n_mcts);
    } else {
      worse_n.push_back(row.n_mcts);
    }
  }
  if (best == nullptr) {
    stop_reason_ = "no run had episodes in its final window";
    return false;
  }
  // (n_mcts, seeds it should have), in the order the cap serves them.
  std::vector<std::pair<int, int>> wanted;
  const std::vector<int> grid = Grid();
  const auto at = std::find(grid.begin(), grid.end(), best->n_mcts);
  auto add_point = [&](std::optional<int> n) {
    if (n.has_value() && *n >= 1 && *n <= kTuneMaxNmcts &&
        !seeds_.contains(*n) &&
        std::find_if(wanted.begin(), wanted.end(), [&](const auto& want) {
          return want.first == *n;
        }) == wanted.end()) {
      wanted.emplace_back(*n, settings_.first_seeds);
    }
  };
  add_point(at == grid.begin() ? std::optional<int>(best->n_mcts / 4)
                               : NiceMidpoint(*(at - 1), best->n_mcts));
  add_point(at + 1 == grid.end() ? std::optional<int>(best->n_mcts * 4)
                                 : NiceMidpoint(best->n_mcts, *(at + 1)));
  // Between neighbours that are both tied with the best, the optimum may
  // lie anywhere: the plateau is refined too, from the best outwards.
  std::vector<std::pair<double, int>> plateau;  // (distance from best, n)
  for (size_t i = 0; i + 1 < grid.size(); ++i) {
    if (std::find(tied_n.begin(), tied_n.end(), grid[i]) != tied_n.end() &&
        std::find(tied_n.begin(), tied_n.end(), grid[i + 1]) != tied_n.end()) {
      if (std::optional<int> n = NiceMidpoint(grid[i], grid[i + 1])) {
        plateau.emplace_back(std::abs(std::log2(*n) - std::log2(best->n_mcts)),
                             *n);
      }
    }
  }
  std::sort(plateau.begin(), plateau.end());
  for (const auto& [distance, n] : plateau) add_point(n);
  std::stable_sort(tied.begin(), tied.end(),
                   [](const BudgetRow* a, const BudgetRow* b) {
                     return *a->mean_final > *b->mean_final;
                   });
  for (const BudgetRow* row : tied) {
    const int seeds = seeds_.at(row->n_mcts);
    if (seeds < settings_.max_seeds) {
      wanted.emplace_back(row->n_mcts,
                          std::min(settings_.max_seeds, 2 * seeds));
    }
  }
  const std::string standing =
      absl::StrCat("best ", best->n_mcts, "; tied at 95%: ", Join(tied_n),
                   "; worse: ", Join(worse_n));
  if (wanted.empty()) {
    stop_reason_ =
        tied.size() == 1
            ? absl::StrCat("Stopped: the best, ", best->n_mcts,
                           ", is separated (every other budget is worse at "
                           "95%) and no grid point is left beside it.")
            : absl::StrCat("Stopped: ", tied.size(),
                           " budgets cannot be told apart at 95% with up to ",
                           settings_.max_seeds,
                           " seeds each, and no grid point is left between "
                           "them or beside the best (",
                           standing, ").");
    return false;
  }
  int left = settings_.max_runs - RunsAsked();
  std::vector<std::string> asked;
  const int runs_before = RunsAsked();
  for (const auto& [n, seeds] : wanted) {
    const int have = seeds_.contains(n) ? seeds_[n] : 0;
    const int more = std::min(left, seeds - have);
    if (more <= 0) break;
    seeds_[n] = have + more;
    left -= more;
    asked.push_back(absl::StrCat(have == 0 ? "new " : "", n, " to ",
                                 SeedRange(have + more)));
  }
  if (asked.empty()) {
    stop_reason_ = absl::StrCat("Stopped: the cap of ", settings_.max_runs,
                                " runs is reached (", standing, ").");
    return false;
  }
  rounds_.push_back(absl::StrCat("Round ", rounds_.size() + 1, " (", standing,
                                 "): ", absl::StrJoin(asked, ", "), " (",
                                 RunsAsked() - runs_before, " runs)."));
  return true;
}

}  // namespace ponder
