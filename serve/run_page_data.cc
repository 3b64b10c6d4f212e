#include "serve/run_page_data.h"

#include <filesystem>
#include <map>
#include <optional>
#include <system_error>
#include <vector>

#include "absl/status/status.h"
#include "experiment/policy_entropy.h"
#include "rundir/records.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"

namespace ponder {
namespace {

// The newest checkpoint: the final one once written, else the latest
// intermediate one.
std::optional<std::string> NewestCheckpoint(const RunDirectory& run) {
  std::error_code error;
  if (std::filesystem::exists(run.final_checkpoint(), error)) {
    return run.final_checkpoint();
  }
  const std::vector<CheckpointFile> checkpoints = run.ListCheckpoints();
  if (checkpoints.empty()) return std::nullopt;
  return checkpoints.back().path;
}

// The value, or null with the error noted, or null alone for a file not
// written yet.
template <typename T, typename Convert>
Json OrNull(const absl::StatusOr<T>& read, Convert convert, Json* errors) {
  if (read.ok()) return convert(*read);
  if (!absl::IsNotFound(read.status())) {
    errors->push_back(std::string(read.status().message()));
  }
  return nullptr;
}

Json EpisodeColumnsOf(const std::vector<EpisodeRow>& rows) {
  Json time = Json::array(), total_return = Json::array(),
       length = Json::array(), traces = Json::array(), actor = Json::array(),
       version = Json::array();
  for (const EpisodeRow& row : rows) {
    time.push_back(row.time_s);
    total_return.push_back(row.result.total_return());
    length.push_back(row.result.length());
    traces.push_back(row.result.traces_per_step());
    actor.push_back(row.actor);
    version.push_back(row.weights_version);
  }
  return {{"time_s", time},   {"return", total_return},
          {"length", length}, {"traces_per_step", traces},
          {"actor", actor},   {"weights_version", version}};
}

Json LearnerColumnsOf(const std::vector<LearnerRow>& rows) {
  Json time = Json::array(), updates = Json::array(), version = Json::array(),
       loss = Json::array();
  for (const LearnerRow& row : rows) {
    time.push_back(row.time_s);
    updates.push_back(row.updates);
    version.push_back(row.weights_version);
    loss.push_back(row.loss);
  }
  return {{"time_s", time},
          {"updates", updates},
          {"weights_version", version},
          {"loss", loss}};
}

// Episodes per actor, and when each last finished one.
Json ActorsOf(const std::vector<EpisodeRow>& rows) {
  std::map<std::string, std::pair<int64_t, double>> by_actor;
  for (const EpisodeRow& row : rows) {
    auto& [episodes, last] = by_actor[row.actor];
    ++episodes;
    last = row.time_s;
  }
  Json actors = Json::array();
  for (const auto& [name, seen] : by_actor) {
    actors.push_back({{"name", name},
                      {"episodes", seen.first},
                      {"last_episode_s", seen.second}});
  }
  return actors;
}

}  // namespace

Json RunPageData(const std::string& run_dir) {
  const RunDirectory run(run_dir);
  Json errors = Json::array();
  const RunLiveness liveness = RunLivenessNow(run_dir);
  Json data = {{"kind", "run"},
               {"liveness", LivenessName(liveness.liveness)},
               {"reason", liveness.reason}};
  const absl::StatusOr<Json> settings = ReadRecordedSettings(run_dir);
  data["settings"] = OrNull(
      settings, [](const Json& s) { return s; }, &errors);
  if (settings.ok()) {
    absl::StatusOr<double> budget_s = JsonGet<double>(*settings, "budget_s");
    data["final_window_start_s"] =
        budget_s.ok() ? Json(*budget_s * (1.0 - kFinalWindowShare))
                      : Json(nullptr);
  }
  const auto to_json = [](const auto& record) { return ToJson(record); };
  data["progress"] = OrNull(ReadRunProgress(run_dir), to_json, &errors);
  data["summary"] = OrNull(ReadRunSummary(run_dir), to_json, &errors);
  data["budget"] = OrNull(ReadBudgetReport(run_dir), to_json, &errors);
  data["budget_so_far"] = OrNull(ReadBudgetSoFar(run_dir), to_json, &errors);
  const absl::StatusOr<std::vector<EpisodeRow>> episodes =
      ReadEpisodesSoFar(run_dir);
  data["episodes"] = OrNull(episodes, EpisodeColumnsOf, &errors);
  data["actors"] = OrNull(episodes, ActorsOf, &errors);
  data["learner"] =
      OrNull(ReadLearnerRowsSoFar(run_dir), LearnerColumnsOf, &errors);
  const std::optional<std::string> checkpoint = NewestCheckpoint(run);
  data["checkpoint"] = checkpoint.has_value()
                           ? Json(std::filesystem::path(*checkpoint)
                                      .lexically_relative(run_dir)
                                      .string())
                           : Json(nullptr);
  data["errors"] = errors;
  return data;
}

absl::StatusOr<Json> EntropyMapData(const std::string& run_dir) {
  const RunDirectory run(run_dir);
  const std::optional<std::string> checkpoint = NewestCheckpoint(run);
  if (!checkpoint.has_value()) {
    return absl::NotFoundError("the run has written no checkpoint yet");
  }
  absl::StatusOr<EntropyGrid> grid = ComputeEntropyGrid(*checkpoint, {});
  if (!grid.ok()) return grid.status();
  return Json{
      {"checkpoint",
       std::filesystem::path(*checkpoint).lexically_relative(run_dir).string()},
      {"xs", grid->xs},
      {"ys", grid->ys},
      {"entropy", grid->entropy},
      {"num_actions", grid->num_actions}};
}

}  // namespace ponder
