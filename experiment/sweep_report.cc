#include "experiment/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"

namespace ponder {
namespace {

// A FormatSpec, not a const char*: clang checks the format at compile time.
std::string Optional(const std::optional<double>& value,
                     const absl::FormatSpec<double>& format) {
  return value.has_value() ? absl::StrFormat(format, *value) : std::string("");
}

void AddSplit(const CategorySeconds& from, double weight, CategorySeconds* to) {
  for (int i = 0; i < kNumTimeCategories; ++i) {
    to->seconds[i] += weight * from.seconds[i];
  }
}

// The run's total ledger in the clock its budget charges.
CategorySeconds ChargedSplit(const BudgetReport& budget) {
  switch (budget.kind) {
    case BudgetKind::kCpu:
      return budget.total.cpu;
    case BudgetKind::kModeled:
      return budget.total.modeled.value_or(CategorySeconds());
    default:
      return budget.total.wall;
  }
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

// The n_mcts column: empty for the rule that sets its own budget.
std::string NmctsText(const SweepRun& run) {
  return run.n_mcts > 0 ? absl::StrCat(run.n_mcts) : std::string();
}

// The first two cells of a table row: rule and n_mcts ("own" for paper).
std::string RowLabel(const BudgetRow& row) {
  return absl::StrCat(row.planning, " | ",
                      row.n_mcts > 0 ? absl::StrCat(row.n_mcts) : "own");
}

std::string Share(double part, double total) {
  return total > 0 ? absl::StrFormat("%.1f (%.0f%%)", part, 100 * part / total)
                   : absl::StrFormat("%.1f", part);
}

}  // namespace

absl::StatusOr<std::vector<RunRecord>> CollectFinishedRuns(
    const std::string& sweep_dir, const SweepConfig& spec) {
  std::vector<RunRecord> records;
  for (const SweepRun& run : spec.Runs()) {
    const std::string dir = "runs/" + run.Name();
    const std::string path = sweep_dir + "/" + dir;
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
    if (!RunFinished(sweep_dir + "/runs/" + runs[i].Name())) {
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
  for (const auto& [key, records] : by_budget) {
    BudgetRow row;
    row.planning = rules[key.first];
    row.n_mcts = key.second;
    row.runs = static_cast<int>(records.size());
    std::vector<double> finals;
    std::vector<double> traces;
    const double weight = 1.0 / records.size();
    for (const RunRecord* record : records) {
      if (record->summary.final_performance.has_value()) {
        finals.push_back(*record->summary.final_performance);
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
  if (best != nullptr) best->best = true;
  return rows;
}

absl::Status WriteSweepCsv(const std::string& path,
                           const std::vector<RunRecord>& runs) {
  std::string text =
      "planning,n_mcts,seed,final_performance,final_window_episodes,"
      "episodes,unfinished_episodes,real_steps,traces,traces_per_step,"
      "updates,weights_version,"
      "samples_dropped,bad_messages,overshoot_s,budget_s,budget_kind,plan_s,"
      "act_s,learn_s,messaging_s,waiting_s,other_s,total_s,dir\n";
  for (const RunRecord& r : runs) {
    const RunSummary& s = r.summary;
    absl::StrAppend(
        &text,
        absl::StrFormat(
            "%s,%s,%d,%s,%d,%d,%d,%d,%d,%s,%d,%d,%d,%d,%.6g,%g,%s,",
            r.run.planning, NmctsText(r.run), r.run.seed,
            Optional(s.final_performance, "%.17g"), s.final_window_episodes,
            s.episodes, s.unfinished_episodes, s.real_steps, s.traces,
            Optional(r.traces_per_step, "%.6g"), s.updates, s.weights_version,
            s.samples_dropped, s.bad_messages, s.overshoot_s, s.budget_s,
            BudgetKindName(s.budget_kind)),
        absl::StrFormat(
            "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%s\n",
            r.split[TimeCategory::kPlan], r.split[TimeCategory::kAct],
            r.split[TimeCategory::kLearn], r.split[TimeCategory::kMessaging],
            r.split[TimeCategory::kWaiting], r.split[TimeCategory::kOther],
            r.split.Total(), r.dir));
  }
  return WriteFileAtomically(path, text);
}

absl::Status WriteResultsMarkdown(const std::string& path,
                                  const SweepConfig& spec,
                                  const std::vector<BudgetRow>& rows,
                                  const std::vector<RunRecord>& runs,
                                  const std::vector<std::string>& notes) {
  std::string text = "# Sweep results\n\n";
  for (const std::string& note : notes) absl::StrAppend(&text, note, "\n\n");
  absl::StrAppend(&text, "Settings shared by every run:");
  for (const std::string& arg : spec.SettingArgs()) {
    // An empty value leaves the setting to its default: not worth a word.
    if (arg.back() != '=') absl::StrAppend(&text, " `", arg, "`");
  }
  absl::StrAppend(
      &text, "; seeds 1..", spec.seeds, ".\n\n",
      "Final performance: mean return of the episodes that finished in the "
      "last 15% of the budget (the paper's figure); mean +- standard error "
      "over seeds. **Bold**: the best budget. Planning: the rule that chose "
      "each step's traces (fixed: n_mcts per step; paper: the original's "
      "adaptive rule at its own budget; the others aim at a mean of n_mcts). "
      "Traces / step: the realised mean traces per real step, mean over "
      "seeds. Fixed at same traces: the fixed rows' final performance at "
      "that mean, linear in log n between the neighbouring fixed budgets "
      "(blank outside them); difference: the rule's minus that.\n\n",
      "| planning | n_mcts | runs | final performance | +- s.e. | "
      "traces / step | fixed at same traces | difference | episodes / run | "
      "real steps / run |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const BudgetRow& row : rows) {
    std::string mean = Optional(row.mean_final, "%.2f");
    if (mean.empty()) mean = "n/a";
    if (row.best) mean = absl::StrCat("**", mean, "** (best)");
    std::string runs_text = absl::StrCat(row.runs);
    if (row.runs_with_final != row.runs) {
      absl::StrAppend(&runs_text, " (", row.runs_with_final,
                      " with episodes in the final window)");
    }
    std::optional<double> difference;
    if (row.mean_final.has_value() && row.fixed_at_same_traces.has_value()) {
      difference = *row.mean_final - *row.fixed_at_same_traces;
    }
    absl::StrAppend(&text, "| ", RowLabel(row), " | ", runs_text, " | ", mean,
                    " | ", Optional(row.standard_error, "%.2f"), " | ",
                    Optional(row.mean_traces_per_step, "%.1f"), " | ",
                    Optional(row.fixed_at_same_traces, "%.2f"), " | ",
                    Optional(difference, "%+.2f"), " | ",
                    absl::StrFormat("%.1f", row.mean_episodes), " | ",
                    absl::StrFormat("%.0f", row.mean_real_steps), " |\n");
  }
  absl::StrAppend(
      &text,
      "\n## Where the time went\n\nSeconds per run in the clock the budget "
      "charges, summed over the run's processes (learner and actors), with "
      "the share of that sum. In the sync schedule the learner waits while "
      "an actor plans and the actor waits while the learner trains, so "
      "on the wall clock waiting is large by design; on the CPU clock it "
      "costs little, and a modeled clock charges only planning, acting and "
      "learning. The last two columns are what the run cost in reality: "
      "wall and CPU seconds summed over its processes.\n\n",
      "| planning | n_mcts | plan | act | learn | messaging | waiting | other "
      "| total | real wall s | real CPU s |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const BudgetRow& row : rows) {
    const CategorySeconds& split = row.mean_split;
    const double total = split.Total();
    absl::StrAppend(&text, "| ", RowLabel(row), " | ",
                    Share(split[TimeCategory::kPlan], total), " | ",
                    Share(split[TimeCategory::kAct], total), " | ",
                    Share(split[TimeCategory::kLearn], total), " | ",
                    Share(split[TimeCategory::kMessaging], total), " | ",
                    Share(split[TimeCategory::kWaiting], total), " | ",
                    Share(split[TimeCategory::kOther], total), " | ",
                    absl::StrFormat("%.1f", total), " | ",
                    absl::StrFormat("%.1f", row.mean_real_wall_s), " | ",
                    absl::StrFormat("%.1f", row.mean_real_cpu_s), " |\n");
  }
  absl::StrAppend(&text,
                  "\n## Runs\n\n| run | planning | n_mcts | seed | final "
                  "performance | episodes | real steps | traces | traces / "
                  "step | updates | overshoot s |\n"
                  "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const RunRecord& r : runs) {
    std::string final_text = Optional(r.summary.final_performance, "%.2f");
    absl::StrAppend(
        &text, "| ", r.dir, " | ", r.run.planning, " | ", NmctsText(r.run),
        " | ", r.run.seed, " | ", final_text.empty() ? "n/a" : final_text,
        " | ", r.summary.episodes, " | ", r.summary.real_steps, " | ",
        r.summary.traces, " | ", Optional(r.traces_per_step, "%.1f"), " | ",
        r.summary.updates, " | ",
        absl::StrFormat("%.3f", r.summary.overshoot_s), " |\n");
  }
  return WriteFileAtomically(path, text);
}

}  // namespace ponder
