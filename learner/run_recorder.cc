#include "learner/run_recorder.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/file_util.h"
#include "common/shortest_decimal.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

absl::StatusOr<FILE*> OpenCsv(const std::string& path, const char* header) {
  FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    return absl::UnavailableError(
        absl::StrCat("cannot write ", path, ": ", std::strerror(errno)));
  }
  std::fputs(header, file);
  std::fflush(file);
  return file;
}

}  // namespace

absl::StatusOr<std::unique_ptr<RunRecorder>> RunRecorder::Open(
    const std::string& dir, const Json& config) {
  std::error_code error;
  std::filesystem::create_directories(dir + "/checkpoints", error);
  if (error) {
    return absl::UnavailableError(absl::StrCat(
        "cannot create the run directory --out=", dir, ": ", error.message()));
  }
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(dir + "/config.json", DumpJson(config) + "\n"));
  PONDER_ASSIGN_OR_RETURN(
      FILE * episodes,
      OpenCsv(dir + "/episodes.csv",
              "time_s,actor,episode,return,length,traces_per_step,"
              "weights_version_first,weights_version_last,mean_depth,"
              "terminated,value_bias,value_abs_error,policy_entropy,sigma,nu,"
              "exploration_c,replay_terminated_share\n"));
  absl::StatusOr<FILE*> learner =
      OpenCsv(dir + "/learner.csv",
              "time_s,updates,loss,value_loss,policy_loss,buffer_size,"
              "weights_version,samples_received,samples_dropped\n");
  if (!learner.ok()) {
    std::fclose(episodes);
    return learner.status();
  }
  return std::unique_ptr<RunRecorder>(new RunRecorder(dir, episodes, *learner));
}

RunRecorder::~RunRecorder() {
  std::fclose(episodes_);
  std::fclose(learner_);
}

absl::Status RunRecorder::AppendLine(FILE* file, const std::string& line) {
  if (std::fputs(line.c_str(), file) < 0 || std::fflush(file) != 0) {
    return absl::UnavailableError(absl::StrCat(
        "cannot append to a CSV in ", dir_, ": ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

absl::Status RunRecorder::AppendEpisode(const EpisodeRow& row) {
  return AppendLine(
      episodes_,
      absl::StrCat(
          absl::StrFormat("%.3f", row.time_s), ",", row.actor, ",", row.episode,
          ",", ShortestDecimal(row.total_return), ",", row.length, ",",
          ShortestDecimal(row.traces_per_step), ",", row.weights_version_first,
          ",", row.weights_version_last, ",", ShortestDecimal(row.mean_depth),
          ",", row.terminated ? 1 : 0, ",", ShortestDecimal(row.value_bias),
          ",", ShortestDecimal(row.value_abs_error), ",",
          ShortestDecimal(row.policy_entropy), ",", ShortestDecimal(row.sigma),
          ",", ShortestDecimal(row.nu), ",", ShortestDecimal(row.exploration_c),
          ",", ShortestDecimal(row.replay_terminated_share), "\n"));
}

absl::Status RunRecorder::AppendLearner(const LearnerRow& row) {
  return AppendLine(
      learner_,
      absl::StrCat(absl::StrFormat("%.3f", row.time_s), ",", row.updates, ",",
                   ShortestDecimal(row.loss), ",",
                   ShortestDecimal(row.value_loss), ",",
                   ShortestDecimal(row.policy_loss), ",", row.buffer_size, ",",
                   row.weights_version, ",", row.samples_received, ",",
                   row.samples_dropped, "\n"));
}

absl::Status RunRecorder::WriteJson(const std::string& name, const Json& json) {
  return WriteFileAtomically(PathOf(name), DumpJson(json) + "\n");
}

absl::Status RunRecorder::WriteStates(const std::string& name,
                                      const ReplayBuffer& buffer) {
  std::string csv;
  if (buffer.size() > 0) {
    const size_t width = buffer.at(0).observation.size();
    for (size_t i = 0; i < width; ++i) {
      absl::StrAppend(&csv, i == 0 ? "" : ",", "o", i);
    }
    csv += '\n';
  }
  for (size_t i = 0; i < buffer.size(); ++i) {
    const std::vector<float>& observation = buffer.at(i).observation;
    for (size_t j = 0; j < observation.size(); ++j) {
      if (j > 0) csv += ',';
      csv += ShortestDecimal(observation[j]);
    }
    csv += '\n';
  }
  return WriteFileAtomically(PathOf(name), csv);
}

std::string RunRecorder::PathOf(const std::string& name) const {
  return dir_ + "/" + name;
}

}  // namespace ponder
