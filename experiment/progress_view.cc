#include "experiment/progress_view.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

double NumberOr(const Json& json, absl::string_view key, double fallback) {
  const Json* value = json.Find(key);
  return value != nullptr && value->is_number() ? value->number() : fallback;
}

}  // namespace

absl::StatusOr<RunProgress> ParseRunProgress(const Json& json) {
  RunProgress progress;
  PONDER_ASSIGN_OR_RETURN(progress.state, json.GetString("state"));
  PONDER_ASSIGN_OR_RETURN(progress.time_s, json.GetNumber("time_s"));
  PONDER_ASSIGN_OR_RETURN(progress.budget_s, json.GetNumber("budget_s"));
  if (const Json* kind = json.Find("budget_kind");
      kind != nullptr && kind->is_string()) {
    progress.budget_kind = kind->string_value();
  }
  progress.episodes = static_cast<int64_t>(NumberOr(json, "episodes", 0));
  if (const Json* mean = json.Find("recent_mean_return");
      mean != nullptr && mean->is_number()) {
    progress.recent_mean_return = mean->number();
  }
  progress.traces_per_s = NumberOr(json, "traces_per_s", 0);
  progress.updates_per_s = NumberOr(json, "updates_per_s", 0);
  progress.weights_version =
      static_cast<int64_t>(NumberOr(json, "weights_version", 0));
  progress.actors_joined = static_cast<int>(NumberOr(json, "actors_joined", 0));
  progress.actors_expected =
      static_cast<int>(NumberOr(json, "actors_expected", 0));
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
