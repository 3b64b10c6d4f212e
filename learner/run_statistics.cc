#include "learner/run_statistics.h"

#include <algorithm>

namespace ponder {

void RunStatistics::AddBatch(const proto::SampleBatch& batch, int64_t dropped) {
  samples_received_ += batch.samples_size();
  samples_dropped_ += dropped;
  const size_t length = batch.samples_size();
  if (step_traces_.size() < length) {
    step_traces_.resize(length, 0);
    step_samples_.resize(length, 0);
  }
  for (size_t t = 0; t < length; ++t) {
    const int64_t traces = batch.samples(t).traces();
    traces_ += traces;
    step_traces_[t] += traces;
    ++step_samples_[t];
  }
}

double RunStatistics::MeanTracesPerStep() const {
  return samples_received_ > 0
             ? static_cast<double>(traces_) / samples_received_
             : 0.0;
}

std::vector<double> RunStatistics::MeanTracesByEpisodeStep() const {
  std::vector<double> means(step_traces_.size());
  for (size_t t = 0; t < means.size(); ++t) {
    if (step_samples_[t] > 0) {
      means[t] = static_cast<double>(step_traces_[t]) / step_samples_[t];
    }
  }
  return means;
}

void RunStatistics::AddEpisode(double time_s, double total_return) {
  ++episodes_;
  recent_returns_.push_back(total_return);
  if (recent_returns_.size() > kRecentEpisodes) recent_returns_.pop_front();
  finished_returns_.emplace_back(time_s, total_return);
}

std::optional<double> RunStatistics::RecentMeanReturn() const {
  if (recent_returns_.empty()) return std::nullopt;
  double sum = 0.0;
  for (double r : recent_returns_) sum += r;
  return sum / static_cast<double>(recent_returns_.size());
}

std::pair<std::optional<double>, int64_t> RunStatistics::FinalPerformance(
    double budget_s) const {
  const double window_start = (1.0 - kFinalWindow) * budget_s;
  double sum = 0.0;
  int64_t count = 0;
  for (const auto& [time_s, total_return] : finished_returns_) {
    if (time_s >= window_start) {
      sum += total_return;
      ++count;
    }
  }
  if (count == 0) return {std::nullopt, 0};
  return {sum / static_cast<double>(count), count};
}

proto::StatisticsState RunStatistics::State() const {
  proto::StatisticsState state;
  state.set_samples_received(samples_received_);
  state.set_samples_dropped(samples_dropped_);
  state.set_episodes(episodes_);
  state.set_unfinished_episodes(unfinished_episodes_);
  state.set_traces(traces_);
  state.set_bad_messages(bad_messages_);
  state.mutable_step_traces()->Assign(step_traces_.begin(), step_traces_.end());
  state.mutable_step_samples()->Assign(step_samples_.begin(),
                                       step_samples_.end());
  for (const auto& [time_s, total_return] : finished_returns_) {
    state.add_finished_time_s(time_s);
    state.add_finished_return(total_return);
  }
  return state;
}

RunStatistics RunStatistics::FromState(const proto::StatisticsState& state) {
  RunStatistics stats;
  const int finished =
      std::min(state.finished_time_s_size(), state.finished_return_size());
  for (int i = 0; i < finished; ++i) {
    stats.AddEpisode(state.finished_time_s(i), state.finished_return(i));
  }
  stats.samples_received_ = state.samples_received();
  stats.samples_dropped_ = state.samples_dropped();
  stats.episodes_ = state.episodes();
  stats.unfinished_episodes_ = state.unfinished_episodes();
  stats.traces_ = state.traces();
  stats.bad_messages_ = state.bad_messages();
  const int steps =
      std::min(state.step_traces_size(), state.step_samples_size());
  stats.step_traces_.assign(state.step_traces().begin(),
                            state.step_traces().begin() + steps);
  stats.step_samples_.assign(state.step_samples().begin(),
                             state.step_samples().begin() + steps);
  return stats;
}

}  // namespace ponder
