#include "actor/episode_player.h"

#include <cmath>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/seed_mix.h"
#include "common/status_macros.h"

namespace ponder {

EpisodePlayer::EpisodePlayer(const EpisodePlayerOptions& options,
                             Environment* real, Environment* model,
                             Evaluator* evaluator, PlanningBudget* budget,
                             const Clock* clock, const PlayerSeeds& seeds)
    : options_(options),
      real_(real),
      budget_(budget),
      clock_(clock),
      seeds_(seeds),
      search_(options.mcts, model, evaluator, seeds.search) {}

absl::Status EpisodePlayer::CheckPrediction(const StepResult& step, int t) {
  real_->Observe(absl::MakeSpan(observation_scratch_));
  const absl::Span<const float> predicted = search_.RootObservation();
  bool same = search_.root_terminal() == step.terminated;
  for (size_t i = 0; i < observation_scratch_.size(); ++i) {
    same = same && predicted[i] == static_cast<float>(observation_scratch_[i]);
  }
  if (same) return absl::OkStatus();
  return absl::InternalError(absl::StrCat(
      "episode player: the search model predicted another state than the "
      "real ",
      std::string(real_->name()), " reached at step ", t,
      " (its snapshot/restore is not exact)"));
}

absl::StatusOr<EpisodeResult> EpisodePlayer::Play(
    absl::FunctionRef<bool()> should_stop) {
  if (real_ == nullptr || budget_ == nullptr || clock_ == nullptr) {
    return absl::InvalidArgumentError(
        "episode player: real environment, budget and clock are required");
  }
  PONDER_RETURN_IF_ERROR(options_.exploration.Validate());
  if (options_.time_limit < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "episode player: time_limit must be >= 0, got ", options_.time_limit));
  }
  const int time_limit =
      options_.time_limit > 0 ? options_.time_limit : real_->time_limit();
  observation_scratch_.resize(real_->observation_size());

  const uint64_t episode = static_cast<uint64_t>(next_episode_++);
  real_->Reset(seeds_.reset + episode);
  search_.Reseed(MixSeed(seeds_.search, episode));
  ++acting_counts_.episodes;
  PONDER_RETURN_IF_ERROR(search_.StartEpisode(real_->Save()));
  EpisodeResult result;
  for (int t = 0;; ++t) {
    const double plan_start = clock_->WallSeconds();
    const int64_t total_steps = total_real_steps_;
    const int traces = budget_->TracesForStep({total_steps, t});
    if (traces < 1) {
      return absl::InvalidArgumentError(absl::StrCat(
          "episode player: the planning budget asked for ", traces,
          " traces at step ", t, "; at least 1 is needed to choose an action"));
    }
    result.exploration_c = options_.exploration.At(total_steps);
    PONDER_ASSIGN_OR_RETURN(
        int ran, search_.Search(traces, result.exploration_c, should_stop));
    if (ran < traces) return result;  // stopped: finished stays false
    StepRecord record;
    RootTargets targets = search_.Targets();
    record.sample.policy = std::move(targets.policy);
    record.sample.value = targets.value;
    real_->Observe(absl::MakeSpan(observation_scratch_));
    record.sample.observation.assign(observation_scratch_.begin(),
                                     observation_scratch_.end());
    record.action = search_.ChooseAction();
    record.traces = ran;
    const double act_start = clock_->WallSeconds();
    PONDER_ASSIGN_OR_RETURN(StepResult step, real_->Step(record.action));
    const double act_end = clock_->WallSeconds();
    ++acting_counts_.real_steps;
    ++total_real_steps_;
    PONDER_RETURN_IF_ERROR(search_.Advance(record.action));
    record.reward = step.reward;
    record.plan_seconds =
        (act_start - plan_start) + (clock_->WallSeconds() - act_end);
    record.act_seconds = act_end - act_start;
    result.total_return += step.reward;
    result.steps.push_back(std::move(record));

    PONDER_RETURN_IF_ERROR(CheckPrediction(step, t));
    result.normalization = search_.normalization();
    if (step.terminated || step.truncated || t + 1 >= time_limit) {
      result.finished = true;
      result.terminated = step.terminated;
      return result;
    }
  }
}

OperationCounts EpisodePlayer::counts() const {
  OperationCounts counts = resumed_counts_;
  counts += search_.counts();
  counts += acting_counts_;
  return counts;
}

PlayerResumePoint EpisodePlayer::resume_point() const {
  return {next_episode_, total_real_steps_, counts(), search_.normalization()};
}

absl::Status EpisodePlayer::Resume(const PlayerResumePoint& point) {
  if (acting_counts_.episodes > 0) {
    return absl::FailedPreconditionError(
        "episode player: Resume must come before the first episode");
  }
  if (point.next_episode < 0 || point.total_real_steps < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "episode player: cannot resume at episode ", point.next_episode,
        " after ", point.total_real_steps, " real steps"));
  }
  const ReturnNormalization& n = point.normalization;
  if (!std::isfinite(n.nu) || !std::isfinite(n.eta) ||
      !std::isfinite(n.sigma) || !(n.sigma > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "episode player: cannot resume with return normalisation nu ", n.nu,
        ", eta ", n.eta, ", sigma ", n.sigma,
        " (all must be finite, sigma > 0)"));
  }
  next_episode_ = point.next_episode;
  total_real_steps_ = point.total_real_steps;
  resumed_counts_ = point.counts;
  search_.set_normalization(n);
  return absl::OkStatus();
}

}  // namespace ponder
