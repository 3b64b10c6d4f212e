// What a learner counts over a run: samples, episodes, steps, traces, bad
// messages, and the returns behind progress.json's recent mean and
// summary.json's final performance.
//
// Batches are whole episodes (learner/episode_assembler.h).
//
//   RunStatistics stats;
//   stats.AddBatch(batch, /*dropped=*/0);
//   if (batch.result().finished()) stats.AddEpisode(budget.Used(), 21.0);
//   std::optional<double> final =
//   stats.FinalPerformance(config.budget_seconds);
#ifndef PONDER_LEARNER_RUN_STATISTICS_H_
#define PONDER_LEARNER_RUN_STATISTICS_H_

#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "proto/ponder.pb.h"
#include "proto/resume_point.pb.h"
#include "rundir/records.h"

namespace ponder {

class RunStatistics {
 public:
  // Episodes in progress.json's recent mean return.
  static constexpr size_t kRecentEpisodes = 20;
  // The paper's final performance: episodes in the last 15% of the budget.
  static constexpr double kFinalWindow = kFinalWindowShare;

  // Every batch, counted or not; `dropped` of its samples were too stale.
  void AddBatch(const proto::SampleBatch& batch, int64_t dropped);
  // A finished episode counted at `time_s` into the budget.
  void AddEpisode(double time_s, double total_return);
  // An episode cut by the deadline, or one played before the budget began.
  void AddUnfinishedEpisode() { ++unfinished_episodes_; }
  void AddBadMessage() { ++bad_messages_; }

  std::optional<double> RecentMeanReturn() const;
  // Mean return of the episodes finished in the last kFinalWindow of a
  // budget of `budget_s`, and how many there were.
  std::pair<std::optional<double>, int64_t> FinalPerformance(
      double budget_s) const;

  int64_t samples_received() const { return samples_received_; }
  int64_t samples_dropped() const { return samples_dropped_; }
  int64_t episodes() const { return episodes_; }
  int64_t unfinished_episodes() const { return unfinished_episodes_; }
  int64_t real_steps() const { return samples_received_; }
  int64_t traces() const { return traces_; }
  // Traces per sample, in all and at each step index of an episode (a
  // batch is a whole episode, its samples in order).
  double MeanTracesPerStep() const;
  std::vector<double> MeanTracesByEpisodeStep() const;
  int64_t bad_messages() const { return bad_messages_; }

  // For a resume point: everything counted so far, and back.
  proto::StatisticsState State() const;
  static RunStatistics FromState(const proto::StatisticsState& state);

 private:
  int64_t samples_received_ = 0;
  int64_t samples_dropped_ = 0;
  int64_t episodes_ = 0;
  int64_t unfinished_episodes_ = 0;
  int64_t traces_ = 0;
  std::vector<int64_t> step_traces_;   // [t]: summed over samples at step t
  std::vector<int64_t> step_samples_;  // [t]: samples at step t
  int64_t bad_messages_ = 0;
  std::deque<double> recent_returns_;
  std::vector<std::pair<double, double>> finished_returns_;  // (time, return)
};

}  // namespace ponder

#endif  // PONDER_LEARNER_RUN_STATISTICS_H_
