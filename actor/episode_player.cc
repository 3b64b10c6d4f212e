#include "actor/episode_player.h"

#include <cmath>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/seed_mix.h"
#include "common/status_macros.h"
#include "planning/mcts_root_search.h"

namespace ponder {
namespace {

// The planning rule's seeds come from a stream of the search seed that no
// other part of a player draws from.
constexpr uint64_t kPlanningStream = uint64_t{1} << 61;

}  // namespace

EpisodePlayer::EpisodePlayer(const EpisodePlayerOptions& options,
                             Environment* real, Environment* model,
                             Evaluator* evaluator, PlanningRule* rule,
                             const Clock* clock, const PlayerSeeds& seeds)
    : options_(options),
      real_(real),
      rule_(rule),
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

absl::Status EpisodePlayer::ApplyPlan(StepPlan plan, int t,
                                      StepRecord* record) {
  const int num_actions = search_.num_actions();
  const auto bad = [t](absl::string_view what) {
    return absl::InvalidArgumentError(absl::StrCat(
        "episode player: the planning rule's ", what, " at step ", t));
  };
  if (!std::isfinite(plan.policy_weight) || plan.policy_weight < 0.0f ||
      !std::isfinite(plan.value_weight) || plan.value_weight < 0.0f) {
    return bad(absl::StrCat("loss weights (", plan.policy_weight, ", ",
                            plan.value_weight, ") are not finite and >= 0"));
  }
  RootTargets targets = search_.Targets();
  if (plan.policy.empty()) {
    record->sample.policy = std::move(targets.policy);
  } else {
    double sum = 0.0;
    bool in_range = static_cast<int>(plan.policy.size()) == num_actions;
    for (float p : plan.policy) {
      in_range = in_range && std::isfinite(p) && p >= 0.0f;
      sum += p;
    }
    if (!in_range || std::abs(sum - 1.0) > 1e-4) {
      return bad(absl::StrCat("policy target of ", plan.policy.size(),
                              " entries is no distribution over ", num_actions,
                              " actions"));
    }
    record->sample.policy = std::move(plan.policy);
  }
  record->sample.value = targets.value;
  record->sample.policy_weight = plan.policy_weight;
  record->sample.value_weight = plan.value_weight;
  absl::StatusOr<std::vector<ActionStats>> root = search_.ActionStatsAt({});
  if (plan.action < 0) {
    record->action = search_.ChooseAction();
  } else if (plan.action >= num_actions || !root.ok() ||
             !(*root)[plan.action].expanded) {
    return bad(
        absl::StrCat("action ", plan.action, " is not a tried root action"));
  } else {
    record->action = plan.action;
  }
  if (root.ok()) {
    for (int a = 1; a < num_actions; ++a) {
      if ((*root)[a].visits > (*root)[record->most_visited].visits) {
        record->most_visited = a;
      }
    }
    record->action_most_visited =
        (*root)[record->action].visits == (*root)[record->most_visited].visits;
  }
  return absl::OkStatus();
}

absl::StatusOr<EpisodeResult> EpisodePlayer::Play(
    absl::FunctionRef<bool()> should_stop) {
  if (real_ == nullptr || rule_ == nullptr || clock_ == nullptr) {
    return absl::InvalidArgumentError(
        "episode player: real environment, planning rule and clock are "
        "required");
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
  rule_->StartEpisode(
      MixSeed(MixSeed(seeds_.search, kPlanningStream), episode));
  ++acting_counts_.episodes;
  PONDER_RETURN_IF_ERROR(search_.StartEpisode(real_->Save()));
  EpisodeResult result;
  for (int t = 0;; ++t) {
    const double plan_start = clock_->WallSeconds();
    const int64_t total_steps = total_real_steps_;
    result.exploration_c = options_.exploration.At(total_steps);
    MctsRootSearch search(&search_, result.exploration_c, should_stop);
    PONDER_ASSIGN_OR_RETURN(StepPlan plan,
                            rule_->PlanStep({total_steps, t}, &search));
    if (search.stopped()) return result;  // finished stays false
    if (search.traces() < 1) {
      return absl::InvalidArgumentError(absl::StrCat(
          "episode player: the planning rule ran no trace at step ", t,
          "; at least 1 is needed to choose an action"));
    }
    StepRecord record;
    real_->Observe(absl::MakeSpan(observation_scratch_));
    record.sample.observation.assign(observation_scratch_.begin(),
                                     observation_scratch_.end());
    PONDER_RETURN_IF_ERROR(ApplyPlan(std::move(plan), t, &record));
    record.traces = search.traces();
    record.normalization = search_.normalization();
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
  return {next_episode_, total_real_steps_, counts(), search_.normalization(),
          rule_ != nullptr ? rule_->State() : std::vector<double>()};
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
  if (rule_ == nullptr && !point.planning_state.empty()) {
    return absl::InvalidArgumentError(
        "episode player: a planning state to restore but no planning rule");
  }
  if (rule_ != nullptr) {
    if (absl::Status restored = rule_->Restore(point.planning_state);
        !restored.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("episode player: cannot resume the planning rule: ",
                       restored.message()));
    }
  }
  next_episode_ = point.next_episode;
  total_real_steps_ = point.total_real_steps;
  resumed_counts_ = point.counts;
  search_.set_normalization(n);
  return absl::OkStatus();
}

}  // namespace ponder
