#include "learner/claim_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "planning/planning_rules.h"
#include "transport/convert.h"

namespace ponder {
namespace {

absl::Status Impossible(absl::string_view what, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat(what, ": ", why));
}

// What the search (mcts/mcts.h) can do in one episode, which starts from a
// tree of only its root, evaluated once: each trace walks down the tree,
// expands at most one node (one model step, one evaluation) and so deepens
// the tree by at most one; each real step moves the root one level down.
// The j-th trace of an episode (from 1), run at real step t (from 0), thus
// walks at most j - t actions. Summed in double, which is exact for any
// count an honest actor reaches and saturates for the absurd ones.
class PathStepBound {
 public:
  // The next step's `traces` (a step cut short, which left no sample, is
  // the last).
  void AddStep(int64_t traces) {
    const double k = static_cast<double>(traces);
    // Traces before + 1 ... before + k, each less the step's index.
    most_ += k * (before_ - steps_) + k * (k + 1) / 2;
    before_ += k;
    ++steps_;
  }
  // `traces` more traces of at most `per_step` a step, as early as they
  // can be: the most a report's unseen episode can hold.
  void AddEarliest(int64_t traces, int64_t per_step) {
    per_step = std::max<int64_t>(per_step, 1);
    const int64_t full = traces / per_step;
    // Full steps alike: their sum in closed form.
    const double k = static_cast<double>(per_step);
    const double n = static_cast<double>(full);
    most_ += n * k * (before_ - steps_) + k * (k + 1) / 2 * n +
             (k - 1) * k * n * (n - 1) / 2;
    before_ += n * k;
    steps_ += n;
    if (traces % per_step > 0) AddStep(traces % per_step);
  }
  int64_t most() const {
    return most_ >= 9.2e18 ? std::numeric_limits<int64_t>::max()
                           : static_cast<int64_t>(most_);
  }

 private:
  double most_ = 0.0;
  double before_ = 0.0;  // traces run at earlier steps
  double steps_ = 0.0;
};

// Of one episode's work from `base` to `counts`: no more model steps than
// traces, no more evaluations than traces and roots, at most
// `most_path_steps` actions walked.
absl::Status CheckSearchCounts(absl::string_view what,
                               const OperationCounts& base,
                               const OperationCounts& counts,
                               int64_t most_path_steps) {
  const int64_t traces = counts.traces - base.traces;
  const int64_t episodes = counts.episodes - base.episodes;
  if (counts.path_steps - base.path_steps > most_path_steps ||
      counts.model_steps - base.model_steps > traces ||
      counts.evaluations - base.evaluations > traces + episodes) {
    return Impossible(
        what, absl::StrCat(
                  "more search steps or evaluations than its "
                  "traces can make (",
                  traces, " traces, at most ", most_path_steps, " path steps; ",
                  counts.path_steps - base.path_steps, " path steps, ",
                  counts.model_steps - base.model_steps, " model steps, ",
                  counts.evaluations - base.evaluations, " evaluations)"));
  }
  return absl::OkStatus();
}

}  // namespace

int MaxTracesPerStep(const ExperimentConfig& config) {
  return PlanningMaxTraces(config.planning, config.n_mcts);
}

absl::Status CheckCountsGrow(const OperationCounts& before,
                             const OperationCounts& after,
                             absl::string_view what) {
  const struct {
    const char* name;
    int64_t before, after;
  } fields[] = {
      {"traces", before.traces, after.traces},
      {"path_steps", before.path_steps, after.path_steps},
      {"model_steps", before.model_steps, after.model_steps},
      {"evaluations", before.evaluations, after.evaluations},
      {"real_steps", before.real_steps, after.real_steps},
      {"episodes", before.episodes, after.episodes},
      {"updates", before.updates, after.updates},
      {"update_samples", before.update_samples, after.update_samples},
      {"training_calls", before.training_calls, after.training_calls},
  };
  for (const auto& field : fields) {
    if (field.after < field.before) {
      return Impossible(what,
                        absl::StrCat("counts.", field.name, " went back from ",
                                     field.before, " to ", field.after));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckReportClaims(const ActorEntry& actor,
                               const OperationCounts& counts,
                               const ExperimentConfig& config,
                               int episode_steps) {
  constexpr char kWhat[] = "ledger_report";
  PONDER_RETURN_IF_ERROR(CheckCountsGrow(actor.counts, counts, kWhat));
  const OperationCounts& base = actor.batch_counts;
  const int64_t steps = episode_steps;
  if (counts.real_steps - base.real_steps > steps ||
      counts.traces - base.traces > steps * MaxTracesPerStep(config) ||
      counts.episodes - base.episodes > 1) {
    return Impossible(kWhat, "counts beyond one episode after the newest");
  }
  PathStepBound path_steps;
  path_steps.AddEarliest(counts.traces - base.traces, MaxTracesPerStep(config));
  PONDER_RETURN_IF_ERROR(
      CheckSearchCounts(kWhat, base, counts, path_steps.most()));
  if (counts.updates != base.updates ||
      counts.update_samples != base.update_samples ||
      counts.training_calls != base.training_calls) {
    return Impossible(kWhat, "an actor's counts claim training");
  }
  return absl::OkStatus();
}

absl::Status CheckBatchClaims(const ActorEntry& actor,
                              const proto::SampleBatch& batch,
                              const ExperimentConfig& config,
                              int episode_steps) {
  constexpr char kWhat[] = "sample_batch";
  const OperationCounts counts = FromProto(batch.counts());
  const OperationCounts& at_last_batch = actor.batch_counts;
  PONDER_RETURN_IF_ERROR(CheckCountsGrow(actor.counts, counts, kWhat));
  PONDER_RETURN_IF_ERROR(CheckCountsGrow(at_last_batch, counts, kWhat));
  const int max_traces = MaxTracesPerStep(config);
  int64_t traces = 0;
  PathStepBound path_steps;
  for (const proto::Sample& sample : batch.samples()) {
    if (sample.traces() > max_traces) {
      return Impossible(kWhat, absl::StrCat("a step with ", sample.traces(),
                                            " traces, more than ", max_traces));
    }
    traces += sample.traces();
    path_steps.AddStep(sample.traces());
  }
  const int64_t steps = counts.real_steps - at_last_batch.real_steps;
  if (steps != batch.samples_size()) {
    return Impossible(kWhat, absl::StrCat(batch.samples_size(),
                                          " samples but counts.real_steps "
                                          "moved by ",
                                          steps));
  }
  const int64_t new_traces = counts.traces - at_last_batch.traces;
  if (new_traces < traces || new_traces > traces + max_traces) {
    return Impossible(kWhat, absl::StrCat("the samples hold ", traces,
                                          " traces but counts.traces moved "
                                          "by ",
                                          new_traces));
  }
  if (counts.episodes - at_last_batch.episodes > 1) {
    return Impossible(kWhat, "counts.episodes moved by more than one");
  }
  // The traces of a step cut short, which left no sample.
  if (new_traces > traces) path_steps.AddStep(new_traces - traces);
  PONDER_RETURN_IF_ERROR(
      CheckSearchCounts(kWhat, at_last_batch, counts, path_steps.most()));
  if (counts.updates != at_last_batch.updates ||
      counts.update_samples != at_last_batch.update_samples ||
      counts.training_calls != at_last_batch.training_calls) {
    return Impossible(kWhat, "an actor's counts claim training");
  }
  const proto::PlayerResume& resume = batch.resume_point();
  const int64_t total_steps =
      actor.resume_point.total_real_steps() + batch.samples_size();
  if (resume.total_real_steps() != total_steps) {
    return Impossible(
        kWhat, absl::StrCat("resume_point.total_real_steps is ",
                            resume.total_real_steps(), ", the samples make it ",
                            total_steps));
  }
  if (!std::isfinite(resume.nu()) || !std::isfinite(resume.eta()) ||
      !std::isfinite(resume.sigma()) || resume.sigma() <= 0.0) {
    return Impossible(kWhat, "resume_point holds an invalid normalisation");
  }
  return absl::OkStatus();
}

}  // namespace ponder
