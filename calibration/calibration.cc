#include "calibration/calibration.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "actor/episode_environments.h"
#include "common/build_info.h"
#include "common/clock.h"
#include "common/sample.h"
#include "common/status_macros.h"
#include "envs/registry.h"
#include "learner/replay_buffer.h"
#include "learner/training_pass.h"
#include "mcts/mcts.h"
#include "net/network.h"
#include "net/trainer.h"

namespace ponder {
namespace {

// Median CPU seconds per call of `op` over `options.batches` batches of at
// least `options.batch_seconds` each. `op` returns how many operations it
// performed (so one call may time a whole loop).
double MedianSecondsPerOp(const CalibrationOptions& options,
                          const std::function<int64_t()>& op) {
  Clock* clock = RealClock::Get();
  std::vector<double> per_op;
  for (int b = 0; b < options.batches; ++b) {
    const double start = clock->CpuSeconds();
    int64_t ops = 0;
    do {
      ops += op();
    } while (clock->CpuSeconds() - start < options.batch_seconds);
    per_op.push_back((clock->CpuSeconds() - start) /
                     static_cast<double>(std::max<int64_t>(ops, 1)));
  }
  std::nth_element(per_op.begin(), per_op.begin() + per_op.size() / 2,
                   per_op.end());
  return per_op[per_op.size() / 2];
}

// Four significant digits, as the shipped profiles write them.
double Rounded(double seconds) {
  return std::stod(absl::StrFormat("%.4g", std::max(seconds, 0.0)));
}

std::string CpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "an unknown CPU";
}

struct EnvironmentCosts {
  double evaluation = 0.0;
  double search_step = 0.0;
  double trace = 0.0;
  double real_step = 0.0;
  double episode = 0.0;
};

absl::StatusOr<EnvironmentCosts> MeasureEnvironment(
    const CalibrationOptions& options, const EnvConfig& config) {
  // The actor's pair: the model has no time limit (the search must not
  // see one), the real world has the episode cap.
  PONDER_ASSIGN_OR_RETURN(EpisodeEnvironments envs,
                          MakeEpisodeEnvironments(config));
  Environment* model = envs.model.get();
  Environment* real = envs.real.get();
  PONDER_ASSIGN_OR_RETURN(
      PolicyValueNetwork network,
      PolicyValueNetwork::Create({.observation_size = model->observation_size(),
                                  .num_actions = model->num_actions()},
                                 options.seed));
  EnvironmentCosts costs;
  std::vector<float> observation(model->observation_size(), 0.1f);
  std::vector<float> priors(model->num_actions());
  float value = 0.0f;
  costs.evaluation = MedianSecondsPerOp(options, [&] {
    network.Evaluate(observation, 1, absl::MakeSpan(priors),
                     absl::MakeSpan(&value, 1));
    return int64_t{1};
  });

  model->Reset(options.seed);
  const Snapshot root = model->Save();
  std::mt19937_64 rng(options.seed);
  absl::Status failure;
  size_t saved_bytes = 0;  // keeps the Save from being optimised away
  costs.search_step = MedianSecondsPerOp(options, [&] {
    failure.Update(model->Restore(root));
    const int action = static_cast<int>(rng() % model->num_actions());
    failure.Update(model->Step(action).status());
    saved_bytes += model->Save().MemoryBytes();
    return int64_t{1};
  });
  if (saved_bytes == 0) return absl::InternalError("calibration: empty saves");
  PONDER_RETURN_IF_ERROR(failure);

  // Real episodes with the search: the search's time less its evaluations
  // and model steps is the per-trace rest; the acting around it is timed
  // apart. One call plays one real step.
  Mcts search(MctsOptions(), model, &network, options.seed);
  Clock* clock = RealClock::Get();
  double search_seconds = 0.0, act_seconds = 0.0, episode_seconds = 0.0;
  int64_t episodes = 0, steps = 0;
  bool need_reset = true;
  const OperationCounts before = search.counts();
  MedianSecondsPerOp(options, [&] {
    if (need_reset) {
      const double start = clock->CpuSeconds();
      real->Reset(options.seed + static_cast<uint64_t>(episodes));
      failure.Update(search.StartEpisode(real->Save()));
      episode_seconds += clock->CpuSeconds() - start;
      ++episodes;
      need_reset = false;
    }
    const double start = clock->CpuSeconds();
    absl::StatusOr<int> ran =
        search.Search(options.n_mcts, 1.0, [] { return false; });
    const double searched = clock->CpuSeconds();
    failure.Update(ran.status());
    search.Targets();
    const int action = search.ChooseAction();
    absl::StatusOr<StepResult> step = real->Step(action);
    failure.Update(step.status());
    failure.Update(search.Advance(action));
    act_seconds += clock->CpuSeconds() - searched;
    search_seconds += searched - start;
    ++steps;
    need_reset = !step.ok() || step->terminated || step->truncated ||
                 real->elapsed_steps() >= envs.time_limit;
    return int64_t{1};
  });
  PONDER_RETURN_IF_ERROR(failure);
  OperationCounts done = search.counts();
  const double traces = static_cast<double>(done.traces - before.traces);
  const double modeled_parts =
      costs.evaluation * static_cast<double>(done.evaluations -
                                             before.evaluations - episodes) +
      costs.search_step *
          static_cast<double>(done.model_steps - before.model_steps);
  costs.trace = (search_seconds - modeled_parts) / std::max(traces, 1.0);
  costs.real_step =
      act_seconds / static_cast<double>(std::max<int64_t>(steps, 1));
  // An episode start evaluates its root; that is charged as an evaluation.
  costs.episode =
      episode_seconds / static_cast<double>(std::max<int64_t>(episodes, 1)) -
      costs.evaluation;
  return costs;
}

struct TrainingCosts {
  double update = 0.0;
  double update_sample = 0.0;
  double training_call = 0.0;
};

absl::StatusOr<TrainingCosts> MeasureTraining(
    const CalibrationOptions& options) {
  // CartPole's network; the training costs scale with the network, which is
  // the same 2 x 256 trunk for every environment up to the input width.
  constexpr int kObservation = 4, kActions = 2, kCapacity = 5000;
  PONDER_ASSIGN_OR_RETURN(
      PolicyValueNetwork network,
      PolicyValueNetwork::Create(
          {.observation_size = kObservation, .num_actions = kActions},
          options.seed));
  Trainer trainer(TrainerOptions(), &network);
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  ReplayBuffer buffer(kCapacity);
  for (int i = 0; i < kCapacity; ++i) {
    Sample sample;
    for (int j = 0; j < kObservation; ++j) {
      sample.observation.push_back(uniform(rng));
    }
    const float p = 0.5f + 0.5f * uniform(rng);
    sample.policy = {p, 1.0f - p};
    sample.value = uniform(rng);
    buffer.Add(std::move(sample));
  }
  absl::Status failure;
  auto update_of = [&](int size) {
    std::vector<const Sample*> batch(size);
    return MedianSecondsPerOp(options, [&] {
      for (const Sample*& sample : batch) {
        sample = &buffer.at(rng() % buffer.size());
      }
      failure.Update(trainer.Update(batch).status());
      return int64_t{1};
    });
  };
  const double update_16 = update_of(16);
  const double update_32 = update_of(32);
  PONDER_RETURN_IF_ERROR(failure);
  TrainingCosts costs;
  costs.update_sample = std::max(0.0, (update_32 - update_16) / 16.0);
  costs.update = std::max(0.0, update_16 - 16.0 * costs.update_sample);
  // A whole per-episode pass; what its updates do not explain is the fixed
  // cost of its calls (the shuffles and minibatch gathering).
  std::vector<Sample> episode(buffer.size() < 200 ? buffer.size() : 200);
  for (size_t i = 0; i < episode.size(); ++i) episode[i] = buffer.at(i);
  TrainingPassReport report;
  CalibrationOptions one_pass = options;
  one_pass.batch_seconds = 1e-9;  // a pass is long: time one per batch
  const double pass = MedianSecondsPerOp(one_pass, [&] {
    absl::StatusOr<TrainingPassReport> done =
        RunEpisodeTrainingPass({}, buffer, episode, &trainer, &rng);
    failure.Update(done.status());
    if (done.ok()) report = *done;
    return int64_t{1};
  });
  PONDER_RETURN_IF_ERROR(failure);
  costs.training_call = std::max(0.0, (pass - report.updates * costs.update -
                                       report.samples * costs.update_sample) /
                                          std::max(report.calls, 1));
  return costs;
}

Json Section(const EnvironmentCosts& env) {
  return {{"trace_s", Rounded(env.trace)},
          {"search_step_s", Rounded(env.search_step)},
          {"replay_path", false},
          {"evaluation_s", Rounded(env.evaluation)},
          {"real_step_s", Rounded(env.real_step)},
          {"episode_s", Rounded(env.episode)}};
}

}  // namespace

absl::StatusOr<Json> CalibrateNativeProfile(const CalibrationOptions& options) {
  if (!(options.batch_seconds > 0.0) || options.batches < 1 ||
      options.n_mcts < 1) {
    return absl::InvalidArgumentError(
        "calibration: batch_seconds must be > 0, batches and n_mcts >= 1");
  }
  PONDER_ASSIGN_OR_RETURN(TrainingCosts training, MeasureTraining(options));
  std::vector<EnvConfig> environments = options.environments;
  if (environments.empty()) {
    for (const std::string& name : EnvironmentNames()) {
      environments.push_back({name, {}});
    }
  }
  // The default section first, then one per environment.
  Json costs = {{"default", Json::object()}};
  for (const EnvConfig& config : environments) {
    PONDER_ASSIGN_OR_RETURN(EnvironmentCosts env,
                            MeasureEnvironment(options, config));
    if (config.name == "cartpole" || costs.size() == 1) {
      costs["default"] = Section(env);
    }
    costs[config.name] = Section(env);
  }
  Json& default_section = costs["default"];
  default_section["update_s"] = Rounded(training.update);
  default_section["update_sample_s"] = Rounded(training.update_sample);
  default_section["training_call_s"] = Rounded(training.training_call);
  default_section["flop_s"] = 0.0;
  const std::string measured = absl::StrFormat(
      "median CPU seconds over %d batches of %.3g s, `ponder calibrate`, on "
      "%s, build %s %s (%s)",
      options.batches, options.batch_seconds, CpuModel(),
      build_info::kGitRevision, build_info::kBuildType,
      build_info::kCompilerFlags);
  return Json{
      {"name", "native"},
      {"description",
       absl::StrCat(
           "This build's own costs, so that a modeled run approximates a "
           "quiet run of the machine it was measured on: ",
           measured,
           ". A trace restores its parent's snapshot and takes one step "
           "(replay_path false), as Ponder's search does; the budget is "
           "checked at every charge, as Ponder's wall and CPU budgets "
           "are. Messaging and waiting are not charged.")},
      {"budget_check", "charge"},
      {"costs", std::move(costs)},
      {"sources",
       {{"default.evaluation_s", "a network evaluation of one state (batch 1)"},
        {"default.search_step_s",
         "a model restore + step + save, from the root"},
        {"default.trace_s",
         absl::StrCat("search CPU seconds at n_mcts ", options.n_mcts,
                      " on an untrained network, less its "
                      "evaluations and model steps, per trace")},
        {"default.real_step_s",
         "targets, action choice, real step and re-rooting"},
        {"default.episode_s",
         "reset and search start, less the root evaluation"},
        {"default.update_s",
         "a minibatch update of 16 less 16 x update_sample_s"},
        {"default.update_sample_s", "(update of 32 - update of 16) / 16"},
        {"default.training_call_s",
         "a full per-episode training pass (5000-sample buffer "
         "and a 200-step episode) less its updates, per call"},
        {"default.flop_s", "0: costs are measured per operation"}}},
  };
}

}  // namespace ponder
