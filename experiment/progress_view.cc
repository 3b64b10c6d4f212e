#include "experiment/progress_view.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"

namespace ponder {

absl::StatusOr<RunProgress> ParseRunProgress(const Json& json) {
  RunProgress progress;
  PONDER_ASSIGN_OR_RETURN(progress.state, JsonGet<std::string>(json, "state"));
  PONDER_ASSIGN_OR_RETURN(progress.time_s, JsonGet<double>(json, "time_s"));
  PONDER_ASSIGN_OR_RETURN(progress.budget_s, JsonGet<double>(json, "budget_s"));
  // The rest is optional: a missing or mistyped field keeps its default.
  if (absl::StatusOr<std::string> kind =
          JsonGet<std::string>(json, "budget_kind");
      kind.ok()) {
    progress.budget_kind = *std::move(kind);
  }
  progress.episodes = JsonGet<int64_t>(json, "episodes").value_or(0);
  if (absl::StatusOr<double> mean = JsonGet<double>(json, "recent_mean_return");
      mean.ok()) {
    progress.recent_mean_return = *mean;
  }
  progress.traces_per_s = JsonGet<double>(json, "traces_per_s").value_or(0);
  progress.updates_per_s = JsonGet<double>(json, "updates_per_s").value_or(0);
  progress.weights_version =
      JsonGet<int64_t>(json, "weights_version").value_or(0);
  progress.actors_joined = JsonGet<int>(json, "actors_joined").value_or(0);
  progress.actors_expected = JsonGet<int>(json, "actors_expected").value_or(0);
  return progress;
}

std::string ProgressBar(double fraction, int width) {
  if (!std::isfinite(fraction)) fraction = 0.0;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(std::lround(fraction * width));
  return absl::StrCat("[", std::string(filled, '#'),
                      std::string(width - filled, '.'), "]");
}

std::string HumanRate(double value) {
  if (!std::isfinite(value)) return "?";
  if (std::fabs(value) >= 1e6) return absl::StrFormat("%.2fM", value / 1e6);
  if (std::fabs(value) >= 1e4) return absl::StrFormat("%.1fk", value / 1e3);
  return absl::StrFormat("%.0f", value);
}

std::string FormatProgressLine(const RunProgress& progress, int bar_width) {
  const double fraction =
      progress.budget_s > 0 ? progress.time_s / progress.budget_s : 0.0;
  std::string line =
      absl::StrFormat("%s %6.1f/%g s %s", ProgressBar(fraction, bar_width),
                      progress.time_s, progress.budget_s, progress.budget_kind);
  if (progress.state == "waiting_for_actors") {
    absl::StrAppend(&line, " | waiting for actors ", progress.actors_joined,
                    "/", progress.actors_expected);
    return line;
  }
  absl::StrAppend(&line, " | ", progress.episodes, " episodes | return ",
                  progress.recent_mean_return.has_value()
                      ? absl::StrFormat("%.1f", *progress.recent_mean_return)
                      : std::string("-"),
                  " | ", HumanRate(progress.traces_per_s), " traces/s | ",
                  HumanRate(progress.updates_per_s), " updates/s | weights v",
                  progress.weights_version);
  if (progress.state != "running")
    absl::StrAppend(&line, " | ", progress.state);
  return line;
}

}  // namespace ponder
