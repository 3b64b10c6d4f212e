#include "learner/run_report.h"

#include <algorithm>
#include <string>
#include <tuple>

namespace ponder {
namespace {

double Overshoot(const RunReportInputs& in) {
  return std::max(0.0, in.elapsed_s - in.config.budget_seconds);
}

}  // namespace

BudgetReport MakeBudgetReport(const RunReportInputs& in) {
  // A modeled budget's report says what it charged at, and what each
  // process's operations cost.
  const Prices* prices = in.budget.prices();
  BudgetReport report;
  report.kind = in.config.budget_kind;
  if (prices != nullptr) {
    report.cost_profile = prices->cost_profile;
    report.budget_check = BudgetCheckName(prices->rates.check);
  }
  report.budget_s = in.config.budget_seconds;
  report.elapsed_s = in.elapsed_s;
  report.overshoot_s = Overshoot(in);
  report.total.name = "total";
  if (prices != nullptr) report.total.modeled.emplace();
  auto add = [&](const std::string& name, const LedgerTotals& ledger,
                 const OperationCounts& counts) -> ProcessBudget& {
    ProcessBudget& process = report.processes.emplace_back();
    process.name = name;
    process.wall = ledger.wall;
    process.cpu = ledger.cpu;
    process.operations = counts;
    report.total.wall += ledger.wall;
    report.total.cpu += ledger.cpu;
    report.total.operations += counts;
    if (prices != nullptr) {
      process.modeled = prices->rates.Charge(counts);
      *report.total.modeled += *process.modeled;
    }
    return process;
  };
  add("learner", in.ledger, in.parts.training->counts());
  for (const ActorEntry& actor : in.roster.slots()) {
    ProcessBudget& slot =
        add(actor.name, actor.TotalLedger(), actor.TotalCounts());
    slot.processes = actor.processes;
  }
  return report;
}

RunSummary MakeRunSummary(const RunReportInputs& in) {
  RunSummary summary;
  summary.env = in.config.env.Canonical();
  summary.n_mcts = in.config.n_mcts;
  summary.seed = in.config.seed;
  summary.schedule = in.parts.training->schedule();
  summary.budget_s = in.config.budget_seconds;
  summary.budget_kind = in.config.budget_kind;
  if (const Prices* prices = in.budget.prices()) {
    summary.cost_profile = prices->cost_profile;
  }
  std::tie(summary.final_performance, summary.final_window_episodes) =
      in.stats.FinalPerformance(in.config.budget_seconds);
  summary.episodes = in.stats.episodes();
  summary.unfinished_episodes = in.stats.unfinished_episodes();
  summary.real_steps = in.stats.real_steps();
  summary.traces = in.stats.traces();
  summary.traces_per_step = {in.stats.MeanTracesPerStep(),
                             in.stats.MeanTracesByEpisodeStep()};
  summary.updates = in.parts.training->updates();
  summary.weights_version = in.weights_version;
  summary.samples_received = in.stats.samples_received();
  summary.samples_dropped = in.stats.samples_dropped();
  summary.bad_messages =
      in.stats.bad_messages() + in.roster.reported_bad_messages();
  summary.overshoot_s = Overshoot(in);
  summary.departures = in.roster.departures();
  summary.checkpoint_failures = in.checkpoint_failures;
  summary.refused_connections = in.refused_connections;
  summary.skipped_updates = in.parts.training->skipped_updates();
  return summary;
}

}  // namespace ponder
