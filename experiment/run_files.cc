#include "experiment/run_files.h"

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

absl::StatusOr<Json> ReadJsonFile(const std::string& path) {
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  if (!json.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": ", json.status().message()));
  }
  return json;
}

absl::Status InFile(const std::string& path, const absl::Status& status) {
  return absl::Status(status.code(),
                      absl::StrCat(path, ": ", status.message()));
}

absl::StatusOr<RunSummary> ParseSummary(const Json& json) {
  RunSummary summary;
  PONDER_ASSIGN_OR_RETURN(summary.env, JsonGet<std::string>(json, "env"));
  PONDER_ASSIGN_OR_RETURN(summary.n_mcts, JsonGet<int>(json, "n_mcts"));
  PONDER_ASSIGN_OR_RETURN(summary.seed, JsonGet<uint64_t>(json, "seed"));
  PONDER_ASSIGN_OR_RETURN(summary.schedule,
                          JsonGet<std::string>(json, "schedule"));
  PONDER_ASSIGN_OR_RETURN(summary.budget_s, JsonGet<double>(json, "budget_s"));
  PONDER_ASSIGN_OR_RETURN(summary.budget_kind,
                          JsonGet<std::string>(json, "budget_kind"));
  // A number, or null when no episode finished in the final window.
  PONDER_ASSIGN_OR_RETURN(const Json* final_performance,
                          JsonFind(json, "final_performance"));
  if (!final_performance->is_null()) {
    PONDER_ASSIGN_OR_RETURN(
        summary.final_performance,
        JsonAs<double>(*final_performance, "key 'final_performance'"));
  }
  const std::pair<const char*, int64_t*> counts[] = {
      {"final_window_episodes", &summary.final_window_episodes},
      {"episodes", &summary.episodes},
      {"unfinished_episodes", &summary.unfinished_episodes},
      {"real_steps", &summary.real_steps},
      {"traces", &summary.traces},
      {"updates", &summary.updates},
      {"weights_version", &summary.weights_version},
      {"samples_received", &summary.samples_received},
      {"samples_dropped", &summary.samples_dropped},
      {"bad_messages", &summary.bad_messages},
  };
  for (const auto& [key, field] : counts) {
    PONDER_ASSIGN_OR_RETURN(*field, JsonGet<int64_t>(json, key));
  }
  PONDER_ASSIGN_OR_RETURN(summary.overshoot_s,
                          JsonGet<double>(json, "overshoot_s"));
  PONDER_ASSIGN_OR_RETURN(summary.finished, JsonGet<bool>(json, "finished"));
  return summary;
}

}  // namespace

absl::StatusOr<RunSummary> ReadRunSummary(const std::string& run_dir) {
  const std::string path = run_dir + "/summary.json";
  PONDER_ASSIGN_OR_RETURN(Json json, ReadJsonFile(path));
  absl::StatusOr<RunSummary> summary = ParseSummary(json);
  if (!summary.ok()) return InFile(path, summary.status());
  return summary;
}

absl::StatusOr<TimeSplit> ReadTimeSplit(const std::string& run_dir,
                                        const std::string& clock) {
  const std::string path = run_dir + "/budget.json";
  PONDER_ASSIGN_OR_RETURN(Json json, ReadJsonFile(path));
  TimeSplit split;
  const std::pair<const char*, double*> fields[] = {
      {"plan", &split.plan},       {"act", &split.act},
      {"learn", &split.learn},     {"messaging", &split.messaging},
      {"waiting", &split.waiting}, {"other", &split.other},
      {"total", &split.total},
  };
  for (const auto& [key, field] : fields) {
    absl::StatusOr<double> value = JsonGet<double>(json, {"total", clock, key});
    if (!value.ok()) return InFile(path, value.status());
    *field = *value;
  }
  return split;
}

bool RunFinished(const std::string& run_dir) {
  absl::StatusOr<RunSummary> summary = ReadRunSummary(run_dir);
  return summary.ok() && summary->finished;
}

std::string FormatRunSummary(const RunSummary& s) {
  return absl::StrFormat(
      "%s n_mcts=%d seed=%d (%s, %g s %s budget): %s\n"
      "  final performance %s (mean return of the %d episodes in the last "
      "15%% of the budget)\n"
      "  %d episodes (+%d unfinished), %d real steps, %d traces, %d updates, "
      "weights v%d\n"
      "  samples received %d, dropped %d; bad messages %d; overshoot %.3f s\n",
      s.env, s.n_mcts, s.seed, s.schedule, s.budget_s, s.budget_kind,
      s.finished ? "finished" : "NOT finished",
      s.final_performance.has_value()
          ? absl::StrFormat("%.2f", *s.final_performance)
          : std::string("n/a"),
      s.final_window_episodes, s.episodes, s.unfinished_episodes, s.real_steps,
      s.traces, s.updates, s.weights_version, s.samples_received,
      s.samples_dropped, s.bad_messages, s.overshoot_s);
}

}  // namespace ponder
