#include "experiment/progress_view.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace ponder {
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
  std::string line = absl::StrFormat(
      "%s %6.1f/%g s %s", ProgressBar(fraction, bar_width), progress.time_s,
      progress.budget_s, BudgetKindName(progress.budget_kind));
  if (progress.state == proto::RUN_STATE_WAITING_FOR_ACTORS) {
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
  if (progress.state != proto::RUN_STATE_RUNNING) {
    absl::StrAppend(&line, " | ", RunStateName(progress.state));
  }
  return line;
}

std::string FormatRunStanding(const RunLiveness& liveness) {
  switch (liveness.liveness) {
    case Liveness::kNotStarted:
      return "starting";
    case Liveness::kLive:
      return absl::StrFormat("%.0f/%g s", liveness.progress->time_s,
                             liveness.progress->budget_s);
    case Liveness::kFinished:
      return "finished";
    case Liveness::kDead:
      break;
  }
  return absl::StrCat("dead: ", liveness.reason);
}

std::string FormatRunSummary(const RunSummary& s) {
  return absl::StrFormat(
      "%s n_mcts=%d seed=%d (%s, %g s %s budget): %s\n"
      "  final performance %s (mean return of the %d episodes in the last "
      "15%% of the budget)\n"
      "  %d episodes (+%d unfinished), %d real steps, %d traces, %d updates, "
      "weights v%d\n"
      "  samples received %d, dropped %d; bad messages %d; overshoot %.3f s\n",
      s.env, s.n_mcts, s.seed, ScheduleName(s.schedule), s.budget_s,
      BudgetKindName(s.budget_kind), s.finished ? "finished" : "NOT finished",
      s.final_performance.has_value()
          ? absl::StrFormat("%.2f", *s.final_performance)
          : std::string("n/a"),
      s.final_window_episodes, s.episodes, s.unfinished_episodes, s.real_steps,
      s.traces, s.updates, s.weights_version, s.samples_received,
      s.samples_dropped, s.bad_messages, s.overshoot_s);
}

}  // namespace ponder
