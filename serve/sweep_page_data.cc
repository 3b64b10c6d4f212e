#include "serve/sweep_page_data.h"

#include <optional>
#include <vector>

#include "experiment/sweep_report.h"
#include "rundir/records.h"
#include "rundir/run_reader.h"
#include "sweepdir/sweep_config_file.h"
#include "sweepdir/sweep_directory.h"
#include "sweepdir/sweep_records.h"
#include "sweepdir/sweep_tables.h"

namespace ponder {
namespace {

Json OrNull(const std::optional<double>& value) {
  return value.has_value() ? Json(*value) : Json(nullptr);
}

// Setting name -> value of each extra axis (--grid); {} without.
Json AxesJson(const SweepSettings& axes) {
  Json json = Json::object();
  for (const auto& [name, value] : axes) json[name] = value;
  return json;
}

Json RowJson(const BudgetRow& row) {
  return {{"axes", AxesJson(row.axes)},
          {"planning", row.planning},
          {"n_mcts", row.n_mcts},
          {"runs", row.runs},
          {"mean_final", OrNull(row.mean_final)},
          {"standard_error", OrNull(row.standard_error)},
          {"mean_traces_per_step", OrNull(row.mean_traces_per_step)},
          {"mean_episodes", row.mean_episodes},
          {"best", row.best}};
}

Json RunJson(const std::string& sweep_dir, const SweepRun& run) {
  const std::string dir = SweepDirectory(sweep_dir).Run(run.Name());
  const RunLiveness liveness = RunLivenessNow(dir);
  Json json = {
      {"name", run.Name()},
      {"dir", SweepDirectory::RunFolder(run.Name())},
      {"axes", AxesJson(run.axes)},
      {"planning", run.planning},
      {"n_mcts", run.n_mcts},
      {"seed", run.seed},
      {"liveness", LivenessName(liveness.liveness)},
      {"reason", liveness.reason},
      {"progress", liveness.progress.has_value() ? ToJson(*liveness.progress)
                                                 : Json(nullptr)}};
  if (liveness.liveness == Liveness::kFinished) {
    absl::StatusOr<RunSummary> summary = ReadRunSummary(dir);
    json["final_performance"] =
        summary.ok() ? OrNull(summary->final_performance) : Json(nullptr);
    json["episodes"] = summary.ok() ? Json(summary->episodes) : Json(nullptr);
  }
  return json;
}

}  // namespace

absl::StatusOr<Json> SweepPageData(const std::string& sweep_dir) {
  absl::StatusOr<SweepConfig> spec = ReadSweepConfig(sweep_dir);
  if (!spec.ok()) return spec.status();
  Json data = {{"kind", "sweep"}, {"spec", spec->ToJson()}};
  Json errors = Json::array();
  Json rows = Json::array();
  absl::StatusOr<std::vector<RunRecord>> finished =
      CollectFinishedRuns(sweep_dir, *spec);
  if (finished.ok()) {
    const std::vector<BudgetRow> budget_rows = AggregateByBudget(*finished);
    for (const BudgetRow& row : budget_rows) rows.push_back(RowJson(row));
    data["results_table"] = ResultsTable(budget_rows);
  } else {
    errors.push_back(std::string(finished.status().message()));
    data["results_table"] = nullptr;
  }
  data["rows"] = rows;
  Json runs = Json::array();
  for (const SweepRun& run : spec->Runs())
    runs.push_back(RunJson(sweep_dir, run));
  data["runs"] = runs;
  data["errors"] = errors;
  return data;
}

}  // namespace ponder
