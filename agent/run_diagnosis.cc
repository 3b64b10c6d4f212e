#include "agent/run_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/types/span.h"
#include "actor/episode_environments.h"
#include "actor/episode_targets.h"
#include "common/seed_mix.h"
#include "common/status_macros.h"
#include "mcts/mcts.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

// The reference searches' seeds come from a stream of the evaluation's
// search seed that its player does not draw from (it uses the episode
// numbers and 2^61).
constexpr uint64_t kReferenceStream = uint64_t{1} << 60;

// `weights` scaled to sum to 1, in double.
std::vector<double> Normalized(absl::Span<const float> weights) {
  double sum = 0.0;
  for (float w : weights) sum += w;
  std::vector<double> p(weights.begin(), weights.end());
  for (double& x : p) x = sum > 0.0 ? x / sum : 1.0 / p.size();
  return p;
}

double Entropy(const std::vector<double>& p) {
  double entropy = 0.0;
  for (double x : p) {
    if (x > 0.0) entropy -= x * std::log(x);
  }
  return std::clamp(entropy, 0.0, std::log(static_cast<double>(p.size())));
}

double TotalVariation(const std::vector<double>& p,
                      const std::vector<double>& q) {
  double distance = 0.0;
  for (size_t a = 0; a < p.size(); ++a) distance += std::abs(p[a] - q[a]);
  return std::min(distance / 2.0, 1.0);
}

int Argmax(const std::vector<double>& p) {
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}

// What the actor ships as the episode's value targets
// (actor/actor_session.cc): the search's V_hat, or the returns under
// --value_target=return, clamped into the value bounds.
absl::StatusOr<std::vector<StepRecord>> TrainedTargets(
    const ExperimentConfig& config, std::vector<StepRecord> steps) {
  PONDER_ASSIGN_OR_RETURN(const WireShape shape, WireShape::For(config));
  if (config.value_target == ValueTarget::kReturn) {
    UseReturnsAsValueTargets(&steps);
  }
  ClampValueTargets(shape.value, &steps);
  return steps;
}

// Replays one played episode from its reset, diagnosing each step before
// taking its recorded action.
class EpisodeReplay {
 public:
  EpisodeReplay(const LoadedEvaluation& loaded, int reference_traces,
                EpisodeEnvironments* envs)
      : loaded_(loaded),
        reference_traces_(reference_traces),
        envs_(envs),
        reference_(MctsOptions(), envs->model.get(), loaded.network.get(),
                   /*seed=*/0),
        observation_(envs->real->observation_size()),
        input_(envs->real->observation_size()),
        prior_(envs->real->num_actions()) {}

  absl::Status Diagnose(const EvaluatedEpisode& episode,
                        std::vector<StepDiagnosis>* rows) {
    PONDER_ASSIGN_OR_RETURN(
        const std::vector<StepRecord> trained,
        TrainedTargets(loaded_.config, episode.step_records));
    Environment* real = envs_->real.get();
    real->Reset(episode.seed);
    for (size_t t = 0; t < trained.size(); ++t) {
      const StepRecord& record = trained[t];
      PONDER_RETURN_IF_ERROR(CheckState(record, episode.episode, t));
      PONDER_ASSIGN_OR_RETURN(StepDiagnosis row,
                              DiagnoseStep(record, episode.episode, t));
      rows->push_back(std::move(row));
      PONDER_ASSIGN_OR_RETURN(const StepResult step, real->Step(record.action));
      if (step.reward != record.reward) {
        return absl::InternalError(absl::StrCat(
            "diagnosis: replaying episode ", episode.episode, " step ", t,
            " gave reward ", step.reward, ", not the ", record.reward,
            " played (the environment is not deterministic)"));
      }
    }
    return absl::OkStatus();
  }

 private:
  // The replay must stand where the played episode stood.
  absl::Status CheckState(const StepRecord& record, int64_t episode, size_t t) {
    envs_->real->Observe(absl::MakeSpan(observation_));
    bool same = record.sample.observation.size() == observation_.size();
    for (size_t i = 0; same && i < observation_.size(); ++i) {
      same =
          record.sample.observation[i] == static_cast<float>(observation_[i]);
    }
    if (same) return absl::OkStatus();
    return absl::InternalError(
        absl::StrCat("diagnosis: replaying episode ", episode,
                     " reached another state at "
                     "step ",
                     t,
                     " than the one played (the environment is not "
                     "deterministic)"));
  }

  absl::StatusOr<StepDiagnosis> DiagnoseStep(const StepRecord& record,
                                             int64_t episode, size_t t) {
    StepDiagnosis row;
    row.episode = episode;
    row.step = static_cast<int>(t);
    row.traces = record.traces;
    row.policy_weight = record.sample.policy_weight;
    row.value_weight = record.sample.value_weight;
    row.action = record.action;
    row.most_visited = record.most_visited;
    row.action_is_most_visited = record.action_most_visited;

    std::copy(observation_.begin(), observation_.end(), input_.begin());
    float value = 0.0f;
    loaded_.network->Evaluate(input_, 1, absl::MakeSpan(prior_),
                              absl::MakeSpan(&value, 1));
    const std::vector<double> prior = Normalized(prior_);
    const std::vector<double> target = Normalized(record.sample.policy);

    reference_.Reseed(MixSeed(
        MixSeed(MixSeed(loaded_.seeds.search, kReferenceStream), episode), t));
    reference_.set_normalization(record.normalization);
    PONDER_RETURN_IF_ERROR(reference_.StartEpisode(envs_->real->Save()));
    PONDER_RETURN_IF_ERROR(reference_
                               .Search(reference_traces_,
                                       loaded_.settings.exploration_c,
                                       [] { return false; })
                               .status());
    const RootTargets reference_targets = reference_.Targets();
    const std::vector<double> reference = Normalized(reference_targets.policy);

    row.prior_entropy = Entropy(prior);
    row.target_entropy = Entropy(target);
    row.reference_entropy = Entropy(reference);
    row.value_net = value;
    row.value_target = record.sample.value;
    row.value_reference = reference_targets.value;
    row.reference_best = Argmax(reference);
    row.target_best_agrees = Argmax(target) == row.reference_best;
    row.target_tv = TotalVariation(target, reference);
    row.prior_tv = TotalVariation(prior, reference);
    return row;
  }

  const LoadedEvaluation& loaded_;
  const int reference_traces_;
  EpisodeEnvironments* envs_;
  Mcts reference_;
  std::vector<double> observation_;
  std::vector<float> input_;
  std::vector<float> prior_;
};

}  // namespace

absl::StatusOr<RunDiagnosis> DiagnoseRun(const DiagnosisOptions& options) {
  if (options.episodes < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "diagnosis: episodes must be >= 1, got ", options.episodes));
  }
  if (options.reference_traces < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("diagnosis: reference_traces must be >= 1, got ",
                     options.reference_traces));
  }
  PONDER_ASSIGN_OR_RETURN(LoadedEvaluation loaded,
                          LoadEvaluation({.run_dir = options.run_dir,
                                          .checkpoint = options.checkpoint,
                                          .episodes = options.episodes,
                                          .n_mcts = std::nullopt}));
  PONDER_ASSIGN_OR_RETURN(const RunEvaluation evaluation,
                          PlayEvaluation(&loaded));
  PONDER_ASSIGN_OR_RETURN(EpisodeEnvironments envs,
                          MakeEpisodeEnvironments(loaded.config.env));
  RunDiagnosis diagnosis;
  diagnosis.settings = evaluation.settings;
  diagnosis.episodes = options.episodes;
  diagnosis.reference_traces = options.reference_traces;
  EpisodeReplay replay(loaded, options.reference_traces, &envs);
  for (const EvaluatedEpisode& episode : evaluation.episodes) {
    PONDER_RETURN_IF_ERROR(replay.Diagnose(episode, &diagnosis.steps));
  }
  return diagnosis;
}

}  // namespace ponder
