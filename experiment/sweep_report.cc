#include "experiment/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "budget/budget_meter.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

void AddSplit(const CategorySeconds& from, double weight, CategorySeconds* to) {
  for (int i = 0; i < kNumTimeCategories; ++i) {
    to->seconds[i] += weight * from.seconds[i];
  }
}

// The run's total ledger in the clock its budget charges.
CategorySeconds ChargedSplit(const BudgetReport& budget) {
  return BudgetMeter::Make(budget.kind, budget.budget_s, /*clock=*/nullptr)
      ->ChargedSplit({budget.total.wall, budget.total.cpu},
                     budget.total.modeled);
}

// summary.json's traces_per_step.mean (written by runs of a binary with
// planning rules), read on its own: RunSummary need not know it.
absl::StatusOr<std::optional<double>> ReadTracesPerStep(
    const std::string& run_dir) {
  const std::string path = RunDirectory(run_dir).summary();
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  if (!json.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": ", json.status().message()));
  }
  absl::StatusOr<double> mean =
      JsonGet<double>(*json, {"traces_per_step", "mean"});
  if (absl::IsNotFound(mean.status())) return std::nullopt;
  if (!mean.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": ", mean.status().message()));
  }
  return *mean;
}

}  // namespace

absl::StatusOr<std::vector<RunRecord>> CollectFinishedRuns(
    const std::string& sweep_dir, const SweepConfig& spec) {
  return CollectFinishedRuns(sweep_dir, spec.Runs());
}

absl::StatusOr<std::vector<RunRecord>> CollectFinishedRuns(
    const std::string& sweep_dir, const std::vector<SweepRun>& runs) {
  std::vector<RunRecord> records;
  for (const SweepRun& run : runs) {
    const std::string dir = SweepDirectory::RunFolder(run.Name());
    const std::string path = SweepDirectory(sweep_dir).Run(run.Name());
    if (!RunFinished(path)) continue;
    RunRecord record;
    record.run = run;
    record.dir = dir;
    PONDER_ASSIGN_OR_RETURN(record.summary, ReadRunSummary(path));
    PONDER_ASSIGN_OR_RETURN(record.traces_per_step, ReadTracesPerStep(path));
    // A summary from before the rules (none) or of a run without samples
    // (0) says nothing; a fixed run's steps all ran n_mcts.
    if (record.traces_per_step.value_or(0.0) <= 0.0 &&
        run.planning == kFixedPlanning) {
      record.traces_per_step = run.n_mcts;
    }
    PONDER_ASSIGN_OR_RETURN(BudgetReport budget, ReadBudgetReport(path));
    record.split = ChargedSplit(budget);
    record.real_wall_s = budget.total.wall.Total();
    record.real_cpu_s = budget.total.cpu.Total();
    records.push_back(std::move(record));
  }
  return records;
}

std::vector<std::string> UnfinishedRuns(const std::string& sweep_dir,
                                        const SweepConfig& spec) {
  std::vector<std::string> unfinished;
  const std::vector<SweepRun> runs = spec.Runs();
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!RunFinished(SweepDirectory(sweep_dir).Run(runs[i].Name()))) {
      unfinished.push_back(absl::StrCat(i, " ", runs[i].Name()));
    }
  }
  return unfinished;
}

MeanAndError MeanWithError(const std::vector<double>& values) {
  MeanAndError result;
  if (values.empty()) return result;
  double sum = 0.0;
  for (double value : values) sum += value;
  result.mean = sum / values.size();
  if (values.size() >= 2) {
    double squares = 0.0;
    for (double value : values) {
      squares += (value - result.mean) * (value - result.mean);
    }
    const double variance = squares / (values.size() - 1);
    result.standard_error = std::sqrt(variance / values.size());
  }
  return result;
}

std::optional<double> FixedCurveAt(const std::vector<BudgetRow>& rows,
                                   double traces) {
  std::vector<std::pair<double, double>> curve;  // (n_mcts, mean final)
  for (const BudgetRow& row : rows) {
    if (row.planning == kFixedPlanning && row.mean_final.has_value()) {
      curve.emplace_back(row.n_mcts, *row.mean_final);
    }
  }
  std::sort(curve.begin(), curve.end());
  for (size_t i = 0; i < curve.size(); ++i) {
    const auto [n, value] = curve[i];
    if (traces == n) return value;
    if (i + 1 < curve.size() && n < traces && traces < curve[i + 1].first) {
      const auto [next_n, next_value] = curve[i + 1];
      const double t = std::log(traces / n) / std::log(next_n / n);
      return value + t * (next_value - value);
    }
  }
  return std::nullopt;
}

std::vector<BudgetRow> AggregateByBudget(const std::vector<RunRecord>& runs) {
  std::vector<std::string> rules;  // in order of first appearance
  std::map<std::pair<size_t, int>, std::vector<const RunRecord*>> by_budget;
  for (const RunRecord& record : runs) {
    auto rule = std::find(rules.begin(), rules.end(), record.run.planning);
    if (rule == rules.end()) rule = rules.insert(rule, record.run.planning);
    by_budget[{rule - rules.begin(), record.run.n_mcts}].push_back(&record);
  }
  std::vector<BudgetRow> rows;
  std::vector<SeedValues> finals_by_seed;  // one per row
  for (const auto& [key, records] : by_budget) {
    BudgetRow row;
    row.planning = rules[key.first];
    row.n_mcts = key.second;
    row.runs = static_cast<int>(records.size());
    std::vector<double> finals;
    SeedValues& by_seed = finals_by_seed.emplace_back();
    std::vector<double> traces;
    const double weight = 1.0 / records.size();
    for (const RunRecord* record : records) {
      if (record->summary.final_performance.has_value()) {
        finals.push_back(*record->summary.final_performance);
        by_seed[record->run.seed] = *record->summary.final_performance;
      }
      if (record->traces_per_step.has_value()) {
        traces.push_back(*record->traces_per_step);
      }
      row.mean_episodes += weight * record->summary.episodes;
      row.mean_real_steps += weight * record->summary.real_steps;
      AddSplit(record->split, weight, &row.mean_split);
      row.mean_real_wall_s += weight * record->real_wall_s;
      row.mean_real_cpu_s += weight * record->real_cpu_s;
    }
    row.runs_with_final = static_cast<int>(finals.size());
    if (!finals.empty()) {
      MeanAndError stats = MeanWithError(finals);
      row.mean_final = stats.mean;
      row.standard_error = stats.standard_error;
    }
    if (!traces.empty()) row.mean_traces_per_step = MeanWithError(traces).mean;
    rows.push_back(row);
  }
  BudgetRow* best = nullptr;
  for (BudgetRow& row : rows) {
    if (row.mean_final.has_value() &&
        (best == nullptr || *row.mean_final > *best->mean_final)) {
      best = &row;
    }
    if (row.planning != kFixedPlanning && row.mean_traces_per_step) {
      row.fixed_at_same_traces = FixedCurveAt(rows, *row.mean_traces_per_step);
    }
  }
  if (best != nullptr) {
    best->best = true;
    const std::vector<BudgetStatistics> statistics =
        CompareWithBest(finals_by_seed, best - rows.data());
    for (size_t i = 0; i < rows.size(); ++i) {
      rows[i].statistics = statistics[i];
    }
  }
  return rows;
}

}  // namespace ponder
