#include "envs/racecar_reference.h"

#include <cmath>
#include <map>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

absl::StatusOr<RaceCarReferenceStep> ParseStep(const Json& record) {
  RaceCarReferenceStep step;
  PONDER_ASSIGN_OR_RETURN(step.action, JsonGet<int>(record, "action"));
  PONDER_ASSIGN_OR_RETURN(step.x, JsonGet<double>(record, "x"));
  PONDER_ASSIGN_OR_RETURN(step.y, JsonGet<double>(record, "y"));
  PONDER_ASSIGN_OR_RETURN(step.yaw, JsonGet<double>(record, "yaw"));
  PONDER_ASSIGN_OR_RETURN(step.reward, JsonGet<double>(record, "reward"));
  return step;
}

absl::StatusOr<RaceCarSequence> ParseSequence(const std::string& name,
                                              const Json& records) {
  if (!records.is_array() || records.size() < 2) {
    return absl::InvalidArgumentError(
        "expected an array of the reset record and at least one step");
  }
  RaceCarSequence sequence;
  sequence.name = name;
  PONDER_ASSIGN_OR_RETURN(sequence.ball_x,
                          JsonGet<double>(records[0], "ballx"));
  PONDER_ASSIGN_OR_RETURN(sequence.ball_y,
                          JsonGet<double>(records[0], "bally"));
  for (size_t t = 1; t < records.size(); ++t) {
    absl::StatusOr<RaceCarReferenceStep> step = ParseStep(records[t]);
    if (!step.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("step ", t, ": ", step.status().message()));
    }
    sequence.steps.push_back(*step);
  }
  return sequence;
}

}  // namespace

absl::StatusOr<std::vector<RaceCarSequence>> ReadRaceCarReference(
    const std::string& path) {
  PONDER_ASSIGN_OR_RETURN(const std::string text, ReadFile(path));
  absl::StatusOr<Json> reference = ParseJson(text);
  if (!reference.ok() || !reference->is_object()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": not a JSON object of sequences ",
                     reference.ok() ? "" : reference.status().message()));
  }
  std::vector<RaceCarSequence> sequences;
  for (const auto& [name, records] : reference->items()) {
    absl::StatusOr<RaceCarSequence> sequence = ParseSequence(name, records);
    if (!sequence.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          path, ": sequence ", name, ": ", sequence.status().message()));
    }
    sequences.push_back(*std::move(sequence));
  }
  return sequences;
}

absl::StatusOr<RaceCarErrors> CompareWithReference(
    const RaceCarSequence& sequence, Environment* env) {
  PONDER_RETURN_IF_ERROR(env->ResetTo({sequence.ball_x, sequence.ball_y}));
  RaceCarErrors errors;
  for (size_t t = 0; t < sequence.steps.size(); ++t) {
    const RaceCarReferenceStep& expected = sequence.steps[t];
    PONDER_ASSIGN_OR_RETURN(const StepResult step, env->Step(expected.action));
    if (step.truncated != (t + 1 == sequence.steps.size())) {
      return absl::FailedPreconditionError(absl::StrCat(
          sequence.name, ": the episode ends at step ", t + 1, " of ",
          sequence.steps.size(), "; use the upstream episode rule"));
    }
    std::map<std::string, double> pose;
    for (const NamedValue& value : env->Diagnostics()) {
      pose[value.name] = value.value;
    }
    errors.position +=
        std::hypot(pose["x"] - expected.x, pose["y"] - expected.y);
    errors.heading +=
        std::abs(std::remainder(pose["yaw"] - expected.yaw, 2 * M_PI));
    errors.reward += std::abs(step.reward - expected.reward);
  }
  const double steps = static_cast<double>(sequence.steps.size());
  errors.position /= steps;
  errors.heading /= steps;
  errors.reward /= steps;
  return errors;
}

}  // namespace ponder
