#include "sweepdir/sweep_tables.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/file_util.h"
#include "sweepdir/recommendation.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

// A FormatSpec, not a const char*: clang checks the format at compile time.
std::string Optional(const std::optional<double>& value,
                     const absl::FormatSpec<double>& format) {
  return value.has_value() ? absl::StrFormat(format, *value) : std::string("");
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

// Whether `run` is one of the runs `row` aggregates.
bool SameBudget(const SweepRun& run, const BudgetRow& row) {
  return run.planning == row.planning && run.n_mcts == row.n_mcts;
}

std::optional<double> Low(const std::optional<ConfidenceInterval>& interval) {
  if (!interval.has_value()) return std::nullopt;
  return interval->low;
}

std::optional<double> High(const std::optional<ConfidenceInterval>& interval) {
  if (!interval.has_value()) return std::nullopt;
  return interval->high;
}

// sweep.csv's cells from mean_ci_low to tied_with_best.
std::string StatisticsCells(const BudgetStatistics& stats) {
  return absl::StrCat(Optional(Low(stats.mean_interval), "%.6g"), ",",
                      Optional(High(stats.mean_interval), "%.6g"), ",",
                      Optional(stats.difference_to_best, "%.6g"), ",",
                      Optional(Low(stats.difference_interval), "%.6g"), ",",
                      Optional(High(stats.difference_interval), "%.6g"), ",",
                      stats.paired_seeds, ",", stats.tied_with_best ? 1 : 0);
}

// "140.21 to 187.30"; empty without an interval.
std::string IntervalText(const std::optional<ConfidenceInterval>& interval) {
  if (!interval.has_value()) return "";
  return absl::StrFormat("%.2f to %.2f", interval->low, interval->high);
}

// How many seeds the difference to the best pairs.
std::string PairedSeedsText(const BudgetRow& row) {
  if (row.best || !row.statistics.difference_to_best.has_value()) return "";
  if (row.statistics.paired_seeds == 0) return "unpaired";
  return absl::StrCat(row.statistics.paired_seeds);
}

// The last cell of a row: how it compares with the best at 95%.
std::string VersusBest(const BudgetRow& row) {
  if (row.best) return "best";
  if (!row.mean_final.has_value()) return "";
  return row.statistics.tied_with_best ? "tied" : "worse";
}

std::string Share(double part, double total) {
  return total > 0 ? absl::StrFormat("%.1f (%.0f%%)", part, 100 * part / total)
                   : absl::StrFormat("%.1f", part);
}

}  // namespace

const std::vector<std::string>& SweepCsvColumns() {
  static const auto* columns =
      new std::vector<std::string>{"planning",
                                   "n_mcts",
                                   "seed",
                                   "final_performance",
                                   "final_window_episodes",
                                   "episodes",
                                   "unfinished_episodes",
                                   "real_steps",
                                   "traces",
                                   "traces_per_step",
                                   "updates",
                                   "weights_version",
                                   "samples_dropped",
                                   "bad_messages",
                                   "overshoot_s",
                                   "budget_s",
                                   "budget_kind",
                                   "plan_s",
                                   "act_s",
                                   "learn_s",
                                   "messaging_s",
                                   "waiting_s",
                                   "other_s",
                                   "total_s",
                                   "dir",
                                   "seed_difference_to_best",
                                   "mean_ci_low",
                                   "mean_ci_high",
                                   "difference_to_best",
                                   "difference_ci_low",
                                   "difference_ci_high",
                                   "paired_seeds",
                                   "tied_with_best"};
  return *columns;
}

absl::Status WriteSweepCsv(const std::string& sweep_dir,
                           const std::vector<RunRecord>& runs,
                           const std::vector<BudgetRow>& rows) {
  const BudgetRow* best = nullptr;
  for (const BudgetRow& row : rows) {
    if (row.best) best = &row;
  }
  SeedValues best_finals;
  for (const RunRecord& r : runs) {
    if (best != nullptr && SameBudget(r.run, *best) &&
        r.summary.final_performance.has_value()) {
      best_finals[r.run.seed] = *r.summary.final_performance;
    }
  }
  std::string text = absl::StrCat(absl::StrJoin(SweepCsvColumns(), ","), "\n");
  for (const RunRecord& r : runs) {
    const RunSummary& s = r.summary;
    std::optional<double> seed_difference;
    auto paired = best_finals.find(r.run.seed);
    if (s.final_performance.has_value() && paired != best_finals.end()) {
      seed_difference = *s.final_performance - paired->second;
    }
    const BudgetStatistics* stats = nullptr;
    for (const BudgetRow& row : rows) {
      if (SameBudget(r.run, row)) stats = &row.statistics;
    }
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
            "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%s,",
            r.split[TimeCategory::kPlan], r.split[TimeCategory::kAct],
            r.split[TimeCategory::kLearn], r.split[TimeCategory::kMessaging],
            r.split[TimeCategory::kWaiting], r.split[TimeCategory::kOther],
            r.split.Total(), r.dir),
        Optional(seed_difference, "%.17g"), ",",
        stats == nullptr ? ",,,,,,," : StatisticsCells(*stats), "\n");
  }
  return WriteFileAtomically(SweepDirectory(sweep_dir).sweep_csv(), text);
}

std::string ResultsTable(const std::vector<BudgetRow>& rows) {
  std::string text =
      "| planning | n_mcts | runs | final performance | +- s.e. | "
      "traces / step | fixed at same traces | difference | episodes / run | "
      "real steps / run | 95% interval | difference to best | its 95% "
      "interval | paired seeds | at 95% |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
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
    absl::StrAppend(
        &text, "| ", RowLabel(row), " | ", runs_text, " | ", mean, " | ",
        Optional(row.standard_error, "%.2f"), " | ",
        Optional(row.mean_traces_per_step, "%.1f"), " | ",
        Optional(row.fixed_at_same_traces, "%.2f"), " | ",
        Optional(difference, "%+.2f"), " | ",
        absl::StrFormat("%.1f", row.mean_episodes), " | ",
        absl::StrFormat("%.0f", row.mean_real_steps), " | ",
        IntervalText(row.statistics.mean_interval), " | ",
        row.best ? std::string()
                 : Optional(row.statistics.difference_to_best, "%+.2f"),
        " | ",
        row.best ? std::string()
                 : IntervalText(row.statistics.difference_interval),
        " | ", PairedSeedsText(row), " | ", VersusBest(row), " |\n");
  }
  return text;
}

absl::Status WriteResultsMarkdown(const std::string& sweep_dir,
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
      "(blank outside them); difference: the rule's minus that. 95% "
      "interval: of the mean, by bootstrap over seeds (",
      kBootstrapResamples,
      " resamples, fixed seed; Hesterberg's expanded percentiles, which "
      "widen it for few seeds as a t interval is widened). Difference to "
      "best: the mean over the seeds both rows ran of this row's final "
      "performance minus the best's (paired seeds; unpaired: the difference "
      "of the means), with its bootstrap interval; at 95%: worse if that "
      "interval lies below 0, else tied. A shared seed gives both runs the "
      "same initial network, start state of every episode and random "
      "streams, not the same episodes: they differ from the first search "
      "on. The best is the highest mean, so it is chosen with its own luck; "
      "a bootstrap interval never leaves the seeds' range, so with n seeds "
      "it covers at most 1 - 2^(1-n) (75% at 3 seeds, 94% at 5).\n\n",
      ResultsTable(rows), "\n", Recommendation(rows), "\n",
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
  return WriteFileAtomically(SweepDirectory(sweep_dir).results(), text);
}

}  // namespace ponder
