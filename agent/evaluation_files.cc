#include "agent/evaluation_files.h"

#include <filesystem>
#include <system_error>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/file_util.h"
#include "common/shortest_decimal.h"
#include "common/status_macros.h"
#include "experiment/figures.h"
#include "rundir/run_directory.h"

namespace ponder {
namespace {

// A CSV cell, quoted when it holds a separator (an environment's options).
std::string Cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

bool HasColumn(const std::vector<NamedValue>& values, const char* name) {
  for (const NamedValue& value : values) {
    if (value.name == name) return true;
  }
  return false;
}

// Whether the episodes carry what the paths figure draws.
bool HasPaths(const RunEvaluation& evaluation) {
  if (evaluation.episodes.empty() ||
      evaluation.episodes[0].diagnostics.empty()) {
    return false;
  }
  const std::vector<NamedValue>& first = evaluation.episodes[0].diagnostics[0];
  return HasColumn(first, "x") && HasColumn(first, "y") &&
         HasColumn(first, "ball_x") && HasColumn(first, "ball_y");
}

absl::Status MakeDirectory(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create ", dir, ": ", error.message()));
  }
  return absl::OkStatus();
}

}  // namespace

const std::vector<std::string>& EvaluationColumns() {
  static const std::vector<std::string> columns = {
      "checkpoint", "env",  "n_mcts", "planning", "actions",    "exploration_c",
      "episode",    "seed", "return", "steps",    "terminated", "traces"};
  return columns;
}

std::string EvaluationCsv(const RunEvaluation& evaluation) {
  const EvaluationSettings& settings = evaluation.settings;
  const std::string played = absl::StrCat(
      Cell(settings.checkpoint), ",", Cell(settings.env), ",", settings.n_mcts,
      ",", Cell(settings.planning), ",", settings.actions, ",",
      ShortestDecimal(settings.exploration_c));
  std::string csv = absl::StrCat(absl::StrJoin(EvaluationColumns(), ","), "\n");
  for (const EvaluatedEpisode& episode : evaluation.episodes) {
    absl::StrAppend(&csv, played, ",", episode.episode, ",", episode.seed, ",",
                    ShortestDecimal(episode.total_return), ",", episode.steps,
                    ",", episode.terminated ? 1 : 0, ",", episode.traces, "\n");
  }
  return csv;
}

std::string EvaluationStepsCsv(const RunEvaluation& evaluation) {
  if (evaluation.episodes.empty() ||
      evaluation.episodes[0].diagnostics.empty()) {
    return "";
  }
  std::string csv = "episode,t";
  for (const NamedValue& value : evaluation.episodes[0].diagnostics[0]) {
    absl::StrAppend(&csv, ",", Cell(value.name));
  }
  csv += "\n";
  for (const EvaluatedEpisode& episode : evaluation.episodes) {
    for (size_t t = 0; t < episode.diagnostics.size(); ++t) {
      absl::StrAppend(&csv, episode.episode, ",", t);
      for (const NamedValue& value : episode.diagnostics[t]) {
        absl::StrAppend(&csv, ",", ShortestDecimal(value.value));
      }
      csv += "\n";
    }
  }
  return csv;
}

absl::StatusOr<std::vector<std::string>> WriteEvaluationFiles(
    const RunEvaluation& evaluation, const std::string& out_dir) {
  PONDER_RETURN_IF_ERROR(MakeDirectory(out_dir));
  const RunDirectory out(out_dir);
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(out.eval_csv(), EvaluationCsv(evaluation)));
  std::vector<std::string> written = {out.eval_csv()};
  const std::string steps = EvaluationStepsCsv(evaluation);
  if (steps.empty()) {
    std::error_code error;
    std::filesystem::remove(out.eval_steps(), error);
    return written;
  }
  PONDER_RETURN_IF_ERROR(WriteFileAtomically(out.eval_steps(), steps));
  written.push_back(out.eval_steps());
  return written;
}

absl::StatusOr<std::vector<std::string>> DrawEvaluationPaths(
    const RunEvaluation& evaluation, const std::string& out_dir) {
  if (!HasPaths(evaluation)) return std::vector<std::string>();
  const RunDirectory out(out_dir);
  PONDER_RETURN_IF_ERROR(MakeDirectory(out.logs()));
  return MakeEvalPathsFigure(out.eval_csv(), out.eval_steps(),
                             out.eval_paths_figure(),
                             out.log("plot_eval_paths"));
}

}  // namespace ponder
