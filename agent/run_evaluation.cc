#include "agent/run_evaluation.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <system_error>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/strip.h"
#include "actor/episode_environments.h"
#include "actor/episode_player.h"
#include "actor/slot_player_factory.h"
#include "common/clock.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "net/checkpoint.h"
#include "net/network.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

// What EvaluateRun plays, once the run has been read and checked.
struct LoadedRun {
  ExperimentConfig config;
  RunSummary summary;
  std::vector<EpisodeRow> episodes;
  std::string checkpoint_name;               // "final" or t<S>
  std::optional<double> checkpoint_seconds;  // an intermediate one's
  Checkpoint checkpoint;
};

std::string CheckpointNames(const RunDirectory& run) {
  std::vector<std::string> names;
  for (const CheckpointFile& file : run.ListCheckpoints()) {
    names.push_back(std::filesystem::path(file.path).stem().string());
  }
  return names.empty() ? "none" : absl::StrJoin(names, ", ");
}

// The checkpoint `requested` names (empty: the final one), read.
absl::Status ReadChosenCheckpoint(const RunDirectory& run,
                                  const std::string& requested,
                                  LoadedRun* loaded) {
  std::string path;
  if (requested.empty() || requested == "final") {
    path = run.final_checkpoint();
    loaded->checkpoint_name = "final";
  } else {
    absl::string_view stem = requested;
    absl::ConsumePrefix(&stem, "checkpoints/");
    absl::ConsumeSuffix(&stem, ".bin");
    for (const CheckpointFile& file : run.ListCheckpoints()) {
      if (std::filesystem::path(file.path).stem().string() == stem) {
        path = file.path;
        loaded->checkpoint_name = std::string(stem);
        loaded->checkpoint_seconds = file.seconds;
      }
    }
    if (path.empty()) {
      return absl::NotFoundError(absl::StrCat(
          run.dir(), " has no checkpoint '", requested,
          "'; its intermediate checkpoints: ", CheckpointNames(run)));
    }
  }
  absl::StatusOr<Checkpoint> checkpoint = ReadCheckpoint(path);
  if (absl::IsNotFound(checkpoint.status()) &&
      !loaded->checkpoint_seconds.has_value()) {
    return absl::NotFoundError(
        absl::StrCat(run.dir(),
                     " has no final network (checkpoint.bin); its "
                     "intermediate checkpoints: ",
                     CheckpointNames(run)));
  }
  if (!checkpoint.ok()) return checkpoint.status();
  loaded->checkpoint = *std::move(checkpoint);
  return absl::OkStatus();
}

// The run's settings must mean here what they meant to the run: the same
// settings hash (an environment or setting whose meaning changed between
// builds changes it) and a network of the sizes this build's environment
// has.
absl::Status CheckSameBuild(const RunDirectory& run, const LoadedRun& loaded) {
  // A plugin's library may have been rebuilt since the run: its file is
  // hashed again and checked against the run's, as an actor's is.
  ExperimentConfig on_disk = loaded.config;
  PONDER_RETURN_IF_ERROR(ResolveEnvFileHash(&on_disk));
  PONDER_ASSIGN_OR_RETURN(const std::string text, ReadFile(run.config()));
  PONDER_ASSIGN_OR_RETURN(const Json json, ParseJson(text));
  PONDER_ASSIGN_OR_RETURN(const std::string recorded,
                          JsonGet<std::string>(json, "settings_hash"));
  const std::string here =
      absl::StrCat(absl::Hex(loaded.config.SettingsHash(), absl::kZeroPad16));
  if (recorded != here) {
    return absl::FailedPreconditionError(absl::StrCat(
        run.config(), " records settings hash ", recorded,
        " but this build hashes the same settings to ", here,
        ": the run was made by a build whose environment or settings "
        "differ from this one's"));
  }
  PONDER_ASSIGN_OR_RETURN(const WireShape shape, WireShape::For(loaded.config));
  if (!(shape.network == loaded.checkpoint.shape)) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the network of ", run.dir(), " (", loaded.checkpoint_name, ") is ",
        loaded.checkpoint.shape.ShapeString(), " but ",
        loaded.config.env.Canonical(), " as this build makes it needs ",
        shape.network.ShapeString(),
        ": the run was made by a build whose environment differs"));
  }
  return absl::OkStatus();
}

absl::StatusOr<LoadedRun> LoadRun(const EvaluationOptions& options) {
  const RunDirectory run(options.run_dir);
  std::error_code error;
  if (!std::filesystem::is_regular_file(run.config(), error)) {
    return absl::NotFoundError(absl::StrCat(
        options.run_dir, " is not a run directory (no ",
        std::filesystem::path(run.config()).filename().string(), ")"));
  }
  LoadedRun loaded;
  PONDER_ASSIGN_OR_RETURN(loaded.config, ReadRunConfig(run.dir()));
  absl::StatusOr<RunSummary> summary = ReadRunSummary(run.dir());
  if (absl::IsNotFound(summary.status())) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the run in ", run.dir(),
        " has not ended (no summary.json); `ponder run --resume` ends a "
        "stopped one"));
  }
  if (!summary.ok()) return summary.status();
  loaded.summary = *std::move(summary);
  PONDER_ASSIGN_OR_RETURN(loaded.episodes, ReadEpisodes(run.dir()));
  PONDER_RETURN_IF_ERROR(
      ReadChosenCheckpoint(run, options.checkpoint, &loaded));
  PONDER_RETURN_IF_ERROR(CheckSameBuild(run, loaded));
  return loaded;
}

// Whether [a, a + a_count) and [b, b + b_count) share a value, modulo 2^64
// (a seed range may wrap around).
bool RangesMeet(uint64_t a, uint64_t a_count, uint64_t b, uint64_t b_count) {
  return (b - a) < a_count || (a - b) < b_count;
}

// Refuses evaluation seeds that a training slot may have reset with.
absl::Status CheckSeedsDisjoint(const LoadedRun& run, uint64_t first_seed,
                                int episodes) {
  // A slot starts no more episodes than the run finished, cut short,
  // lost with a departed actor, and had in play at the end.
  const uint64_t started = static_cast<uint64_t>(
      run.summary.episodes + run.summary.unfinished_episodes +
      run.summary.departures + run.config.actors);
  for (int slot = 0; slot < run.config.actors; ++slot) {
    const uint64_t slot_first =
        SlotPlayerFactory::SlotSeeds(run.config, slot).reset;
    if (RangesMeet(slot_first, started, first_seed, episodes)) {
      return absl::InternalError(absl::StrCat(
          "the evaluation's reset seeds ", first_seed, " + [0, ", episodes,
          ") meet those actor slot ", slot, " trained with (", slot_first,
          " + [0, ", started, ")); evaluate fewer episodes"));
    }
  }
  return absl::OkStatus();
}

// The exploration constant the run's actors had reached by the checkpoint.
double ExplorationAt(const LoadedRun& run) {
  double c = ExplorationSchedule{run.config.c_start, run.config.c_end,
                                 run.config.c_decay_steps}
                 .At(0);
  for (const EpisodeRow& row : run.episodes) {
    if (run.checkpoint_seconds.has_value() &&
        row.time_s > *run.checkpoint_seconds) {
      break;
    }
    c = row.result.exploration_c();
  }
  return c;
}

// The raw policy's actions in one episode: the largest prior at each step.
absl::StatusOr<std::vector<int>> PlayRawPolicy(Environment* env, int time_limit,
                                               uint64_t seed,
                                               PolicyValueNetwork* network) {
  env->Reset(seed);
  std::vector<int> actions;
  std::vector<double> observation(env->observation_size());
  std::vector<float> input(env->observation_size());
  std::vector<float> priors(network->num_actions());
  float value = 0.0f;
  for (int t = 0; t < time_limit; ++t) {
    env->Observe(absl::MakeSpan(observation));
    std::copy(observation.begin(), observation.end(), input.begin());
    network->Evaluate(input, 1, absl::MakeSpan(priors),
                      absl::MakeSpan(&value, 1));
    const int action = static_cast<int>(
        std::max_element(priors.begin(), priors.end()) - priors.begin());
    actions.push_back(action);
    PONDER_ASSIGN_OR_RETURN(const StepResult step, env->Step(action));
    if (step.terminated || step.truncated) break;
  }
  return actions;
}

// Replays `actions` from the reset `seed`, recording what each step gave:
// one record for both modes, with the environment's diagnostics.
absl::Status Replay(Environment* env, const std::vector<int>& actions,
                    EvaluatedEpisode* episode) {
  env->Reset(episode->seed);
  const bool has_diagnostics = !env->Diagnostics().empty();
  if (has_diagnostics) episode->diagnostics.push_back(env->Diagnostics());
  for (int action : actions) {
    PONDER_ASSIGN_OR_RETURN(const StepResult step, env->Step(action));
    episode->total_return += step.reward;
    episode->terminated = step.terminated;
    if (has_diagnostics) episode->diagnostics.push_back(env->Diagnostics());
  }
  episode->steps = static_cast<int>(actions.size());
  episode->actions = actions;
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<LoadedEvaluation> LoadEvaluation(
    const EvaluationOptions& options) {
  if (options.episodes < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "evaluation: episodes must be >= 1, got ", options.episodes));
  }
  if (options.n_mcts.has_value() && *options.n_mcts < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "evaluation: n_mcts must be >= 0 (0: the raw policy), got ",
        *options.n_mcts));
  }
  PONDER_ASSIGN_OR_RETURN(const LoadedRun run, LoadRun(options));
  LoadedEvaluation loaded;
  loaded.config = run.config;
  ExperimentConfig& config = loaded.config;
  config.n_mcts = options.n_mcts.value_or(run.config.n_mcts);
  const bool search = config.n_mcts > 0;
  loaded.settings = {
      .checkpoint = run.checkpoint_name,
      .env = config.env.Canonical(),
      .n_mcts = config.n_mcts,
      .planning = search ? config.planning.rule : "none",
      .actions = search && !config.argmax_actions ? "sample" : "argmax",
      .exploration_c = search ? ExplorationAt(run) : 0.0};
  config.c_start = config.c_end = loaded.settings.exploration_c;
  config.c_decay_steps = 0;
  loaded.episodes = options.episodes;
  loaded.seeds = SlotPlayerFactory::SlotSeeds(config, kEvaluationSlot);
  PONDER_RETURN_IF_ERROR(
      CheckSeedsDisjoint(run, loaded.seeds.reset, options.episodes));
  PONDER_ASSIGN_OR_RETURN(
      PolicyValueNetwork network,
      PolicyValueNetwork::Create(run.checkpoint.shape, /*seed=*/0));
  PONDER_RETURN_IF_ERROR(network.SetParameters(run.checkpoint.parameters));
  loaded.network = std::make_unique<PolicyValueNetwork>(std::move(network));
  return loaded;
}

absl::StatusOr<RunEvaluation> PlayEvaluation(LoadedEvaluation* loaded) {
  const ExperimentConfig& config = loaded->config;
  const bool search = config.n_mcts > 0;
  RunEvaluation evaluation;
  evaluation.settings = loaded->settings;
  // The replays' environment, and the raw policy's.
  PONDER_ASSIGN_OR_RETURN(EpisodeEnvironments envs,
                          MakeEpisodeEnvironments(config.env));
  std::optional<SlotPlayerFactory> players;
  std::unique_ptr<EpisodePlayer> player;
  if (search) {
    PONDER_ASSIGN_OR_RETURN(
        players, SlotPlayerFactory::Create(config, RealClock::Get()));
    PONDER_ASSIGN_OR_RETURN(
        player, players->Make(kEvaluationSlot, loaded->network.get()));
  }
  std::vector<double> returns;
  for (int e = 0; e < loaded->episodes; ++e) {
    EvaluatedEpisode episode;
    episode.episode = e;
    episode.seed = loaded->seeds.reset + e;
    std::vector<int> actions;
    if (search) {
      PONDER_ASSIGN_OR_RETURN(EpisodeResult played,
                              player->Play([] { return false; }));
      for (const StepRecord& step : played.steps) {
        actions.push_back(step.action);
        episode.traces += step.traces;
      }
      PONDER_RETURN_IF_ERROR(Replay(envs.real.get(), actions, &episode));
      if (episode.total_return != played.total_return) {
        return absl::InternalError(absl::StrCat(
            "evaluation: replaying episode ", e, " of ", config.env.Canonical(),
            " returned ", episode.total_return, ", not the ",
            played.total_return, " played (its reset is not deterministic)"));
      }
      episode.step_records = std::move(played.steps);
    } else {
      PONDER_ASSIGN_OR_RETURN(
          actions, PlayRawPolicy(envs.real.get(), envs.time_limit, episode.seed,
                                 loaded->network.get()));
      PONDER_RETURN_IF_ERROR(Replay(envs.real.get(), actions, &episode));
    }
    returns.push_back(episode.total_return);
    evaluation.episodes.push_back(std::move(episode));
  }
  evaluation.returns = MeanWithError(returns);
  return evaluation;
}

absl::StatusOr<RunEvaluation> EvaluateRun(const EvaluationOptions& options) {
  PONDER_ASSIGN_OR_RETURN(LoadedEvaluation loaded, LoadEvaluation(options));
  return PlayEvaluation(&loaded);
}

}  // namespace ponder
