#include "sweepdir/sweep_tables.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/file_util.h"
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

// The first cells of a table row: its axes' values, rule and n_mcts ("own"
// for paper).
std::string RowLabel(const BudgetRow& row) {
  std::string label;
  for (const auto& [name, value] : row.axes) {
    absl::StrAppend(&label, value, " | ");
  }
  return absl::StrCat(label, row.planning, " | ",
                      row.n_mcts > 0 ? absl::StrCat(row.n_mcts) : "own");
}

// The names of the extra axes: every run and row of a sweep has the same.
std::vector<std::string> AxisNames(const SweepSettings& axes) {
  std::vector<std::string> names;
  for (const auto& [name, value] : axes) names.push_back(name);
  return names;
}

// A table's header and separator lines, with a column per extra axis before
// `columns` (which start with planning and n_mcts).
std::string TableHead(const std::vector<BudgetRow>& rows,
                      const std::vector<std::string>& columns) {
  std::vector<std::string> names =
      rows.empty() ? std::vector<std::string>() : AxisNames(rows.front().axes);
  names.insert(names.end(), columns.begin(), columns.end());
  std::string head = absl::StrCat("| ", absl::StrJoin(names, " | "), " |\n|");
  for (size_t i = 0; i < names.size(); ++i) absl::StrAppend(&head, "---|");
  return absl::StrCat(head, "\n");
}

// "1..3" for seeds 1..N, as results.md said before seeds could be chosen,
// else "4..6" or "1, 3, 7".
std::string SeedsSentence(const std::vector<int>& seeds) {
  if (!seeds.empty() && seeds == SeedRange(seeds.front(), seeds.back())) {
    return absl::StrCat(seeds.front(), "..", seeds.back());
  }
  return absl::StrJoin(seeds, ", ");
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
                                   "dir"};
  return *columns;
}

absl::Status WriteSweepCsv(const std::string& sweep_dir,
                           const std::vector<RunRecord>& runs) {
  std::vector<std::string> header = runs.empty()
                                        ? std::vector<std::string>()
                                        : AxisNames(runs.front().run.axes);
  header.insert(header.end(), SweepCsvColumns().begin(),
                SweepCsvColumns().end());
  std::string text = absl::StrCat(absl::StrJoin(header, ","), "\n");
  for (const RunRecord& r : runs) {
    const RunSummary& s = r.summary;
    for (const auto& [name, value] : r.run.axes) {
      absl::StrAppend(&text, value, ",");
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
            "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%s\n",
            r.split[TimeCategory::kPlan], r.split[TimeCategory::kAct],
            r.split[TimeCategory::kLearn], r.split[TimeCategory::kMessaging],
            r.split[TimeCategory::kWaiting], r.split[TimeCategory::kOther],
            r.split.Total(), r.dir));
  }
  return WriteFileAtomically(SweepDirectory(sweep_dir).sweep_csv(), text);
}

std::string ResultsTable(const std::vector<BudgetRow>& rows) {
  std::string text =
      TableHead(rows, {"planning", "n_mcts", "runs", "final performance",
                       "+- s.e.", "traces / step", "fixed at same traces",
                       "difference", "episodes / run", "real steps / run"});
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
  absl::StrAppend(&text, "; seeds ", SeedsSentence(spec.seeds));
  for (const auto& [name, values] : spec.grid) {
    absl::StrAppend(&text, "; across `--", name, "=",
                    absl::StrJoin(values, ","), "`");
  }
  absl::StrAppend(
      &text, ".\n\n",
      "Final performance: mean return of the episodes that finished in the "
      "last 15% of the budget (the paper's figure); mean +- standard error "
      "over seeds. **Bold**: the best budget",
      spec.grid.empty() ? "" : " of each combination of the extra axes",
      ". Planning: the rule that chose "
      "each step's traces (fixed: n_mcts per step; paper: the original's "
      "adaptive rule at its own budget; the others aim at a mean of n_mcts). "
      "Traces / step: the realised mean traces per real step, mean over "
      "seeds. Fixed at same traces: the fixed rows' final performance at "
      "that mean, linear in log n between the neighbouring fixed budgets "
      "(blank outside them); difference: the rule's minus that.\n\n",
      ResultsTable(rows),
      "\n## Where the time went\n\nSeconds per run in the clock the budget "
      "charges, summed over the run's processes (learner and actors), with "
      "the share of that sum. In the sync schedule the learner waits while "
      "an actor plans and the actor waits while the learner trains, so "
      "on the wall clock waiting is large by design; on the CPU clock it "
      "costs little, and a modeled clock charges only planning, acting and "
      "learning. The last two columns are what the run cost in reality: "
      "wall and CPU seconds summed over its processes.\n\n",
      TableHead(rows,
                {"planning", "n_mcts", "plan", "act", "learn", "messaging",
                 "waiting", "other", "total", "real wall s", "real CPU s"}));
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
