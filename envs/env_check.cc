#include "envs/env_check.h"

#include <algorithm>
#include <bit>
#include <deque>
#include <memory>
#include <random>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/types/span.h"
#include "common/clock.h"
#include "common/status_macros.h"
#include "envs/registry.h"

namespace ponder {
namespace {

// Enough steps to meet every kind of bug, few enough for a slow physics
// environment to be checked in seconds.
constexpr int kMaxRolloutSteps = 1000;
constexpr int kRestorePoints = 16;
constexpr int kShortTimeLimit = 3;
constexpr int kBatchOperations = 32;

// What one step gave.
struct Outcome {
  std::vector<double> observation;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  int elapsed = 0;
};

// One episode from a reset with random actions: what it observed, did and
// got, the snapshots before each step (and after the last) if asked for,
// and the error that cut it short, if any.
struct Rollout {
  uint64_t seed = 0;
  std::vector<double> initial;
  std::vector<int> actions;
  std::vector<Outcome> steps;
  std::vector<Snapshot> snapshots;
  absl::Status error;
};

absl::StatusOr<Outcome> StepOnce(Environment& env, int action) {
  PONDER_ASSIGN_OR_RETURN(const StepResult result, env.Step(action));
  return Outcome{.observation = env.Observation(),
                 .reward = result.reward,
                 .terminated = result.terminated,
                 .truncated = result.truncated,
                 .elapsed = env.elapsed_steps()};
}

Rollout Play(Environment& env, uint64_t seed, bool snapshots) {
  Rollout rollout;
  rollout.seed = seed;
  env.Reset(seed);
  rollout.initial = env.Observation();
  std::mt19937_64 rng(seed);
  while (static_cast<int>(rollout.steps.size()) < kMaxRolloutSteps) {
    if (snapshots) rollout.snapshots.push_back(env.Save());
    const int action = static_cast<int>(rng() % env.num_actions());
    absl::StatusOr<Outcome> outcome = StepOnce(env, action);
    if (!outcome.ok()) {
      rollout.error = absl::Status(
          outcome.status().code(),
          absl::StrCat("seed ", seed, ", step ", rollout.steps.size() + 1, ": ",
                       outcome.status().message()));
      return rollout;
    }
    rollout.actions.push_back(action);
    rollout.steps.push_back(*std::move(outcome));
    if (rollout.steps.back().terminated || rollout.steps.back().truncated) {
      break;
    }
  }
  if (snapshots) rollout.snapshots.push_back(env.Save());
  return rollout;
}

bool SameBits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

std::optional<std::string> ObservationMismatch(const std::vector<double>& a,
                                               const std::vector<double>& b) {
  if (a.size() != b.size()) {
    return absl::StrCat(b.size(), " observation values, not ", a.size());
  }
  for (size_t i = 0; i < a.size(); ++i) {
    if (!SameBits(a[i], b[i])) {
      return absl::StrCat("observation value ", i, " is ", b[i], ", not ",
                          a[i]);
    }
  }
  return std::nullopt;
}

std::optional<std::string> OutcomeMismatch(const Outcome& a, const Outcome& b) {
  if (auto observation = ObservationMismatch(a.observation, b.observation)) {
    return observation;
  }
  if (!SameBits(a.reward, b.reward)) {
    return absl::StrCat("reward ", b.reward, ", not ", a.reward);
  }
  if (a.terminated != b.terminated || a.truncated != b.truncated) {
    return absl::StrCat("terminated/truncated ", b.terminated, "/", b.truncated,
                        ", not ", a.terminated, "/", a.truncated);
  }
  if (a.elapsed != b.elapsed) {
    return absl::StrCat("elapsed steps ", b.elapsed, ", not ", a.elapsed);
  }
  return std::nullopt;
}

// Where `again` first departs from `first` (steps from `from` on), saying
// what `again` has and the original had.
std::optional<std::string> StepsMismatch(absl::Span<const Outcome> first,
                                         absl::Span<const Outcome> again,
                                         size_t from) {
  for (size_t i = 0; i < std::min(first.size(), again.size()); ++i) {
    if (auto mismatch = OutcomeMismatch(first[i], again[i])) {
      return absl::StrCat("step ", from + i + 1, ": ", *mismatch);
    }
  }
  if (first.size() != again.size()) {
    return absl::StrCat("the episode ends after ", from + again.size(),
                        " steps, not ", from + first.size());
  }
  return std::nullopt;
}

std::optional<std::string> RolloutMismatch(const Rollout& first,
                                           const Rollout& again) {
  if (auto initial = ObservationMismatch(first.initial, again.initial)) {
    return absl::StrCat("after the reset: ", *initial);
  }
  return StepsMismatch(first.steps, again.steps, 0);
}

EnvCheck Pass(std::string name, std::string detail) {
  return {std::move(name), true, std::move(detail)};
}
EnvCheck Fail(std::string name, std::string detail) {
  return {std::move(name), false, std::move(detail)};
}

class Checker {
 public:
  Checker(const EnvConfig& config, const EnvCheckOptions& options,
          const EnvSpec& spec)
      : config_(config), options_(options), spec_(spec) {}

  EnvCheck Description(const Environment& env) const {
    const std::string name = "description";
    if (env.observation_size() != spec_.observation_size ||
        env.num_actions() != spec_.num_actions ||
        env.time_limit() != spec_.max_episode_steps) {
      return Fail(
          name, absl::StrCat("built: ", env.observation_size(), " values, ",
                             env.num_actions(), " actions, time limit ",
                             env.time_limit(),
                             "; described: ", spec_.observation_size, ", ",
                             spec_.num_actions, ", ", spec_.max_episode_steps));
    }
    if (spec_.observation_bounds.size() !=
        static_cast<size_t>(spec_.observation_size)) {
      return Fail(
          name,
          absl::StrCat("bounds for ", spec_.observation_bounds.size(),
                       " observation values, not ", spec_.observation_size));
    }
    return Pass(name,
                "the environment built has the sizes and time limit its "
                "description gives");
  }

  EnvCheck ResetDeterministic() {
    const std::string name = "reset_deterministic";
    absl::StatusOr<std::unique_ptr<Environment>> one = Make(config_);
    absl::StatusOr<std::unique_ptr<Environment>> other = Make(config_);
    if (!one.ok()) return Fail(name, std::string(one.status().message()));
    if (!other.ok()) return Fail(name, std::string(other.status().message()));
    for (int i = 0; i < options_.episodes; ++i) {
      const uint64_t seed = options_.seed + i;
      const Rollout first = Keep(Play(**one, seed, false));
      const Rollout again = Keep(Play(**one, seed, false));
      const Rollout fresh = Keep(Play(**other, seed, false));
      for (const Rollout* rollout : {&first, &again, &fresh}) {
        if (!rollout->error.ok()) {
          return Fail(name, std::string(rollout->error.message()));
        }
      }
      if (auto mismatch = RolloutMismatch(first, again)) {
        return Fail(
            name, absl::StrCat("seed ", seed,
                               ", the same instance reset again: ", *mismatch));
      }
      if (auto mismatch = RolloutMismatch(first, fresh)) {
        return Fail(name, absl::StrCat("seed ", seed,
                                       ", another instance: ", *mismatch));
      }
    }
    return Pass(name, absl::StrCat(options_.episodes,
                                   " seeds, each reset twice in one instance "
                                   "and once in another: the same episodes "
                                   "bit for bit"));
  }

  EnvCheck SaveRestoreExact() {
    const std::string name = "save_restore_exact";
    absl::StatusOr<std::unique_ptr<Environment>> real = Make(config_);
    absl::StatusOr<std::unique_ptr<Environment>> model = Make(config_);
    if (!real.ok()) return Fail(name, std::string(real.status().message()));
    if (!model.ok()) return Fail(name, std::string(model.status().message()));
    int replays = 0;
    for (int i = 0; i < options_.episodes; ++i) {
      const uint64_t seed = options_.seed + options_.episodes + i;
      const Rollout rollout = Keep(Play(**real, seed, true));
      if (!rollout.error.ok()) {
        return Fail(name, std::string(rollout.error.message()));
      }
      // The model starts elsewhere: a snapshot must carry the whole state.
      (*model)->Reset(seed + 1);
      const size_t steps = rollout.steps.size();
      const size_t points = std::min<size_t>(kRestorePoints, steps + 1);
      for (size_t p = 0; p < points; ++p) {
        // From the last point back, so that the real environment always
        // stands somewhere else when a snapshot is restored.
        const size_t k = steps - p * steps / points;
        for (Environment* env : {real->get(), model->get()}) {
          const char* where =
              env == real->get() ? "the same instance" : "another instance";
          if (auto fault = ReplayFrom(*env, rollout, k)) {
            return Fail(name, absl::StrCat("seed ", seed, ", restored at step ",
                                           k, " into ", where, ": ", *fault));
          }
          ++replays;
        }
      }
    }
    return Pass(name, absl::StrCat(replays,
                                   " replays from restored snapshots (in the "
                                   "same instance and in another) bit for "
                                   "bit the originals"));
  }

  // Over every rollout the other checks played; one cut short by an error
  // leaves the check unproven.
  EnvCheck ObservationBounds() const {
    const std::string name = "observation_bounds";
    if (const absl::Status* error = FirstError()) {
      return Fail(name, std::string(error->message()));
    }
    int64_t seen = 0;
    for (const Rollout& rollout : played_) {
      std::vector<const std::vector<double>*> observations = {&rollout.initial};
      for (const Outcome& step : rollout.steps) {
        observations.push_back(&step.observation);
      }
      for (size_t t = 0; t < observations.size(); ++t) {
        const std::vector<double>& observation = *observations[t];
        if (observation.size() != static_cast<size_t>(spec_.observation_size)) {
          return Fail(name,
                      absl::StrCat("seed ", rollout.seed, ", step ", t, ": ",
                                   observation.size(), " values, not ",
                                   spec_.observation_size));
        }
        for (size_t i = 0; i < observation.size(); ++i) {
          const Interval& bounds = spec_.observation_bounds[i];
          if (!bounds.Contains(observation[i])) {
            return Fail(name, absl::StrCat("seed ", rollout.seed, ", step ", t,
                                           ": observation value ", i, " is ",
                                           observation[i], ", outside [",
                                           bounds.low, ", ", bounds.high, "]"));
          }
        }
        ++seen;
      }
    }
    return Pass(name, absl::StrCat(seen,
                                   " observations inside their "
                                   "declared bounds"));
  }

  EnvCheck RewardRange() const {
    const std::string name = "reward_range";
    if (const absl::Status* error = FirstError()) {
      return Fail(name, std::string(error->message()));
    }
    int64_t seen = 0;
    for (const Rollout& rollout : played_) {
      for (size_t t = 0; t < rollout.steps.size(); ++t) {
        const double reward = rollout.steps[t].reward;
        if (!spec_.reward.Contains(reward)) {
          return Fail(name, absl::StrCat("seed ", rollout.seed, ", step ",
                                         t + 1, ": reward ", reward,
                                         " is outside [", spec_.reward.low,
                                         ", ", spec_.reward.high, "]"));
        }
        ++seen;
      }
    }
    return Pass(name, absl::StrCat(seen, " rewards inside [", spec_.reward.low,
                                   ", ", spec_.reward.high, "]"));
  }

  EnvCheck TimeLimit() {
    const std::string name = "time_limit";
    // The default limit over the rollouts played so far.
    for (const Rollout& rollout : played_) {
      if (auto fault = LimitFault(rollout, spec_.max_episode_steps)) {
        return Fail(name, *fault);
      }
    }
    const int limit = std::min(kShortTimeLimit, spec_.max_episode_steps);
    EnvConfig short_config = config_;
    short_config.options["time_limit"] = absl::StrCat(limit);
    absl::StatusOr<std::unique_ptr<Environment>> env = Make(short_config);
    if (!env.ok()) {
      return Fail(name, absl::StrCat("--time_limit=", limit, ": ",
                                     env.status().message()));
    }
    int truncated = 0;
    for (int i = 0; i < options_.episodes; ++i) {
      const Rollout rollout = Keep(Play(**env, options_.seed + i, false));
      if (!rollout.error.ok()) {
        return Fail(name, std::string(rollout.error.message()));
      }
      if (auto fault = LimitFault(rollout, limit)) {
        return Fail(name, absl::StrCat("--time_limit=", limit, ": ", *fault));
      }
      truncated += rollout.steps.back().truncated;
      // The episode has ended: one more step must be refused.
      absl::StatusOr<StepResult> after = (*env)->Step(0);
      if (!absl::IsFailedPrecondition(after.status())) {
        return Fail(
            name,
            absl::StrCat("--time_limit=", limit, ", seed ", rollout.seed,
                         ": a step after the episode's end gave ",
                         after.ok() ? "a result" : after.status().ToString(),
                         ", not a FailedPrecondition error"));
      }
    }
    return Pass(name,
                absl::StrCat("no episode outlives its limit; with "
                             "--time_limit=",
                             limit, " ", truncated, " of ", options_.episodes,
                             " episodes truncated at step ", limit,
                             "; a step after the end is refused"));
  }

  // Medians over batches of each operation, from a state mid-episode.
  absl::StatusOr<EnvCosts> Costs() {
    PONDER_ASSIGN_OR_RETURN(std::unique_ptr<Environment> env, Make(config_));
    env->Reset(options_.seed);
    std::mt19937_64 rng(options_.seed);
    auto random_action = [&] {
      return static_cast<int>(rng() % env->num_actions());
    };
    for (int i = 0; i < kBatchOperations / 4; ++i) {
      PONDER_ASSIGN_OR_RETURN(const StepResult step,
                              env->Step(random_action()));
      if (step.terminated || step.truncated) env->Reset(options_.seed + i + 1);
    }
    const Snapshot middle = env->Save();
    PONDER_RETURN_IF_ERROR(env->Restore(middle));
    std::vector<double> step_s, save_s, restore_s;
    for (int batch = 0; batch < options_.timing_batches; ++batch) {
      PONDER_RETURN_IF_ERROR(env->Restore(middle));
      int steps = 0;
      double start = MonotonicSeconds();
      while (steps < kBatchOperations) {
        PONDER_ASSIGN_OR_RETURN(const StepResult step,
                                env->Step(random_action()));
        ++steps;
        if (step.terminated || step.truncated) break;
      }
      step_s.push_back((MonotonicSeconds() - start) / steps);

      start = MonotonicSeconds();
      for (int i = 0; i < kBatchOperations; ++i) {
        [[maybe_unused]] const Snapshot snapshot = env->Save();
      }
      save_s.push_back((MonotonicSeconds() - start) / kBatchOperations);

      start = MonotonicSeconds();
      for (int i = 0; i < kBatchOperations; ++i) {
        PONDER_RETURN_IF_ERROR(env->Restore(middle));
      }
      restore_s.push_back((MonotonicSeconds() - start) / kBatchOperations);
    }
    return EnvCosts{.step_s = Median(step_s),
                    .save_s = Median(save_s),
                    .restore_s = Median(restore_s),
                    .snapshot_bytes = middle.MemoryBytes()};
  }

 private:
  static absl::StatusOr<std::unique_ptr<Environment>> Make(
      const EnvConfig& config) {
    return MakeEnvironment(config);
  }

  static double Median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2,
                     values.end());
    return values[values.size() / 2];
  }

  const absl::Status* FirstError() const {
    for (const Rollout& rollout : played_) {
      if (!rollout.error.ok()) return &rollout.error;
    }
    return nullptr;
  }

  // Keeps a rollout for the checks of bounds and limits.
  const Rollout& Keep(Rollout rollout) {
    played_.push_back(std::move(rollout));
    return played_.back();
  }

  // Restores the snapshot before step k of `rollout` into `env` and replays
  // the rest; the first difference from the original, if any.
  static std::optional<std::string> ReplayFrom(Environment& env,
                                               const Rollout& rollout,
                                               size_t k) {
    if (absl::Status restored = env.Restore(rollout.snapshots[k]);
        !restored.ok()) {
      return absl::StrCat("restore failed: ", restored.message());
    }
    const std::vector<double>& expected =
        k == 0 ? rollout.initial : rollout.steps[k - 1].observation;
    if (auto mismatch = ObservationMismatch(expected, env.Observation())) {
      return absl::StrCat("the restored observation: ", *mismatch);
    }
    if (env.elapsed_steps() != static_cast<int>(k)) {
      return absl::StrCat("the restored elapsed steps are ",
                          env.elapsed_steps(), ", not ", k);
    }
    std::vector<Outcome> replayed;
    for (size_t t = k; t < rollout.actions.size(); ++t) {
      absl::StatusOr<Outcome> outcome = StepOnce(env, rollout.actions[t]);
      if (!outcome.ok()) {
        return absl::StrCat("step ", t + 1, ": ", outcome.status().message());
      }
      replayed.push_back(*std::move(outcome));
    }
    return StepsMismatch(absl::MakeConstSpan(rollout.steps).subspan(k),
                         replayed, k);
  }

  // Whether `rollout` kept `limit`: truncated exactly at the limit, never
  // longer.
  static std::optional<std::string> LimitFault(const Rollout& rollout,
                                               int limit) {
    for (size_t t = 0; t < rollout.steps.size(); ++t) {
      const int step = static_cast<int>(t) + 1;
      if (rollout.steps[t].truncated != (step == limit)) {
        return absl::StrCat("seed ", rollout.seed, ": truncated is ",
                            rollout.steps[t].truncated, " at step ", step,
                            " of a ", limit, "-step limit");
      }
    }
    return std::nullopt;
  }

  const EnvConfig config_;
  const EnvCheckOptions options_;
  const EnvSpec spec_;
  // Every rollout the checks played (a deque: Keep's references stay valid).
  std::deque<Rollout> played_;
};

std::string Duration(double seconds) {
  if (seconds < 1e-6) return absl::StrFormat("%.0f ns", seconds * 1e9);
  if (seconds < 1e-3) return absl::StrFormat("%.1f us", seconds * 1e6);
  return absl::StrFormat("%.2f ms", seconds * 1e3);
}

}  // namespace

bool EnvCheckReport::passed() const {
  return std::all_of(checks.begin(), checks.end(),
                     [](const EnvCheck& check) { return check.passed; });
}

std::string EnvCheckReport::Text() const {
  std::string text = absl::StrCat("ponder check-env: ", env, "\n");
  if (!file_hash.empty()) {
    absl::StrAppend(&text, "  library hash ", file_hash, "\n");
  }
  absl::StrAppend(&text, "  observation ", spec.observation_size, " values, ",
                  spec.num_actions, " actions, time limit ",
                  spec.max_episode_steps, ", reward in [", spec.reward.low,
                  ", ", spec.reward.high, "]\n");
  int passed_checks = 0;
  for (const EnvCheck& check : checks) {
    passed_checks += check.passed;
    absl::StrAppend(&text, check.passed ? "  PASS " : "  FAIL ", check.name,
                    ": ", check.detail, "\n");
  }
  if (costs.has_value()) {
    absl::StrAppend(&text, "  cost (medians): step ", Duration(costs->step_s),
                    ", save ", Duration(costs->save_s), ", restore ",
                    Duration(costs->restore_s), "; a snapshot holds ",
                    costs->snapshot_bytes, " bytes\n");
  } else {
    absl::StrAppend(&text, "  cost: not measured (", costs_error, ")\n");
  }
  absl::StrAppend(&text, passed_checks, " of ", checks.size(),
                  " checks passed\n");
  return text;
}

absl::StatusOr<EnvCheckReport> CheckEnvironment(
    const EnvConfig& config, const EnvCheckOptions& options) {
  EnvCheckReport report;
  report.env = config.Canonical();
  PONDER_ASSIGN_OR_RETURN(report.spec, DescribeEnvironment(config));
  PONDER_ASSIGN_OR_RETURN(report.file_hash, EnvironmentFileHash(config));
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<Environment> env,
                          MakeEnvironment(config));
  Checker checker(config, options, report.spec);
  report.checks.push_back(checker.Description(*env));
  report.checks.push_back(checker.ResetDeterministic());
  report.checks.push_back(checker.SaveRestoreExact());
  report.checks.push_back(checker.TimeLimit());
  report.checks.push_back(checker.ObservationBounds());
  report.checks.push_back(checker.RewardRange());
  absl::StatusOr<EnvCosts> costs = checker.Costs();
  if (costs.ok()) {
    report.costs = *costs;
  } else {
    report.costs_error = std::string(costs.status().message());
  }
  return report;
}

}  // namespace ponder
