// `ponder eval`: plays an ended run's network again (agent/run_evaluation.h)
// and writes eval.csv (agent/evaluation_files.h), for RaceCar also the
// figure of the paths driven.
//
//   ponder eval --run=runs/cp8 --episodes=20              # the run's n_mcts
//   ponder eval --run=runs/cp8 --episodes=20 --n_mcts=0   # the raw policy
//   ponder eval --run=runs/cp8 --checkpoint=t250 --out=evals/cp8-t250
//
// Exits 0 when the episodes were played and written, 2 for bad flags, 1
// otherwise (not a run directory, no such checkpoint, another build's
// environment, ...).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "agent/evaluation_files.h"
#include "agent/run_evaluation.h"
#include "cli/flag_values.h"
#include "cli/out_flag.h"
#include "cli/subcommand.h"

ABSL_FLAG(std::string, run, "",
          "The run directory whose network `ponder eval` plays (it must have "
          "ended). --n_mcts is then the traces per real step, by default the "
          "run's own; --n_mcts=0 plays the raw policy (the action of the "
          "largest prior). eval.csv goes into the run directory unless --out "
          "names another folder.");
ABSL_FLAG(std::string, checkpoint, "",
          "The network to play: empty or final for the run's final one "
          "(checkpoint.bin), or an intermediate checkpoint, t<SECONDS> as in "
          "its checkpoints/ folder.");
ABSL_FLAG(int, episodes, 10, "Episodes to play, >= 1.");

namespace ponder::cli {
namespace {

int Fail(const absl::Status& status, int code) {
  std::fprintf(stderr, "ponder eval: %s\n",
               std::string(status.message()).c_str());
  return code;
}

// --n_mcts when given: an integer >= 0.
absl::StatusOr<std::optional<int>> NmctsFlag() {
  if (!FlagGivenOnCommandLine("n_mcts")) return std::optional<int>();
  const std::string text = FlagValue("n_mcts");
  int n_mcts = 0;
  if (!absl::SimpleAtoi(text, &n_mcts) || n_mcts < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--n_mcts must be an integer >= 0 (0: the raw policy), got '", text,
        "'"));
  }
  return n_mcts;
}

std::string Describe(const RunEvaluation& evaluation) {
  const EvaluationSettings& settings = evaluation.settings;
  const std::string played =
      settings.n_mcts == 0
          ? std::string("the raw policy (argmax)")
          : absl::StrFormat("n_mcts=%d (%s, actions %s, c=%g)", settings.n_mcts,
                            settings.planning, settings.actions,
                            settings.exploration_c);
  double steps = 0.0;
  for (const EvaluatedEpisode& episode : evaluation.episodes) {
    steps += episode.steps;
  }
  const MeanAndError& returns = evaluation.returns;
  return absl::StrFormat(
      "%s, %s network, %s: %d episodes\n  return %.2f +- %s (mean +- s.e.), "
      "%.1f steps per episode\n",
      settings.env, settings.checkpoint, played, evaluation.episodes.size(),
      returns.mean,
      returns.standard_error.has_value()
          ? absl::StrFormat("%.2f", *returns.standard_error)
          : std::string("n/a"),
      steps / evaluation.episodes.size());
}

int EvalMain(const std::vector<char*>& args) {
  if (!args.empty()) {
    return Fail(absl::InvalidArgumentError(
                    absl::StrCat("unexpected argument '", args[0], "'")),
                2);
  }
  EvaluationOptions options;
  options.run_dir = absl::GetFlag(FLAGS_run);
  options.checkpoint = absl::GetFlag(FLAGS_checkpoint);
  options.episodes = absl::GetFlag(FLAGS_episodes);
  if (options.run_dir.empty()) {
    return Fail(absl::InvalidArgumentError(
                    "--run must name a run directory, e.g. --run=runs/cp8"),
                2);
  }
  if (options.episodes < 1) {
    return Fail(absl::InvalidArgumentError(absl::StrCat(
                    "--episodes must be >= 1, got ", options.episodes)),
                2);
  }
  absl::StatusOr<std::optional<int>> n_mcts = NmctsFlag();
  if (!n_mcts.ok()) return Fail(n_mcts.status(), 2);
  options.n_mcts = *n_mcts;

  absl::StatusOr<RunEvaluation> evaluation = EvaluateRun(options);
  if (!evaluation.ok()) return Fail(evaluation.status(), 1);
  std::fputs(Describe(*evaluation).c_str(), stdout);
  const std::string out = absl::GetFlag(FLAGS_out).empty()
                              ? options.run_dir
                              : absl::GetFlag(FLAGS_out);
  absl::StatusOr<std::vector<std::string>> files =
      WriteEvaluationFiles(*evaluation, out);
  if (!files.ok()) return Fail(files.status(), 1);
  for (const std::string& file : *files) {
    std::printf("wrote %s\n", file.c_str());
  }
  // As `ponder sweep`'s figures: a figure that cannot be drawn fails the
  // command, after the results are written.
  absl::StatusOr<std::vector<std::string>> figures =
      DrawEvaluationPaths(*evaluation, out);
  if (!figures.ok()) return Fail(figures.status(), 1);
  for (const std::string& figure : *figures) {
    std::printf("wrote %s\n", figure.c_str());
  }
  return 0;
}

}  // namespace

extern const Subcommand kEvalCommand = {
    .name = "eval",
    .summary =
        "play an ended run's network (or a checkpoint of it) again, "
        "with search or the raw policy, into eval.csv",
    .flags = {"run", "checkpoint", "episodes", "n_mcts", "out"},
    .run = EvalMain,
};

}  // namespace ponder::cli
