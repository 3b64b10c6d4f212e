#include "experiment/figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/file_util.h"
#include "common/status_macros.h"
#include "experiment/child_process.h"
#include "experiment/plot_script.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"
#include "sweepdir/sweep_config_file.h"
#include "sweepdir/sweep_directory.h"
#include "sweepdir/sweep_records.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;

constexpr int kMatplotlibMissing = 3;  // plot_sweep.py's exit code

// Up to `count` entries spread evenly, always keeping the first and last.
template <typename T>
std::vector<T> Spread(const std::vector<T>& all, int count) {
  if (static_cast<int>(all.size()) <= count || count < 2) return all;
  std::vector<T> chosen;
  for (int i = 0; i < count; ++i) {
    chosen.push_back(all[std::lround(i * (all.size() - 1.0) / (count - 1))]);
  }
  return chosen;
}

absl::Status WriteEntropyGrids(const std::string& sweep_dir,
                               const SweepConfig& spec,
                               const FigureOptions& options) {
  const SweepDirectory sweep(sweep_dir);
  const std::string data_dir = sweep.figure_data();
  std::error_code error;
  fs::create_directories(data_dir, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create ", data_dir, ": ", error.message()));
  }
  std::string index = "n_mcts,seed,time_s,max_entropy,file,states\n";
  for (int n_mcts : spec.n_mcts) {
    if (!options.entropy_n_mcts.empty() &&
        std::find(options.entropy_n_mcts.begin(), options.entropy_n_mcts.end(),
                  n_mcts) == options.entropy_n_mcts.end()) {
      continue;
    }
    // The first finished seed: one run's network per budget.
    for (int seed = 1; seed <= spec.seeds; ++seed) {
      const std::string run_dir = sweep.Run(SweepRun{n_mcts, seed}.Name());
      if (!RunFinished(run_dir)) continue;
      for (const CheckpointFile& checkpoint :
           Spread(RunDirectory(run_dir).ListCheckpoints(),
                  options.entropy_checkpoints)) {
        const double seconds = checkpoint.seconds;
        PONDER_ASSIGN_OR_RETURN(
            EntropyGrid grid,
            ComputeEntropyGrid(checkpoint.path, options.grid));
        const std::string file =
            SweepDirectory::EntropyGridFile(n_mcts, seed, seconds);
        PONDER_RETURN_IF_ERROR(
            WriteFileAtomically(sweep.FigureData(file), EntropyGridCsv(grid)));
        // The states visited up to this checkpoint, when the learner kept
        // them.
        std::string states_file;
        if (absl::StatusOr<std::string> states =
                ReadFile(checkpoint.states_path);
            states.ok()) {
          states_file = SweepDirectory::StatesFile(n_mcts, seed, seconds);
          PONDER_RETURN_IF_ERROR(
              WriteFileAtomically(sweep.FigureData(states_file), *states));
        }
        absl::StrAppend(
            &index,
            absl::StrFormat("%d,%d,%g,%.6g,%s,%s\n", n_mcts, seed, seconds,
                            std::log(grid.num_actions), file, states_file));
      }
      break;
    }
  }
  return WriteFileAtomically(sweep.entropy_index(), index);
}

// Runs a figure script (argv[0] is the Python) to its end, its output to
// `log`.
absl::Status RunFigureScript(const std::vector<std::string>& argv,
                             const std::string& name, const std::string& log) {
  PONDER_ASSIGN_OR_RETURN(
      ChildProcess python,
      ChildProcess::Spawn({.argv = argv, .log_path = log, .name = name}));
  const int code = *python.WaitFor(1e9);
  if (code == kMatplotlibMissing) {
    return absl::FailedPreconditionError(absl::StrCat(
        "matplotlib is missing for ", argv[0],
        " (Debian: apt-get install python3-matplotlib); see ", log));
  }
  if (code != 0) {
    return absl::InternalError(absl::StrCat(name, " exited with code ", code,
                                            "; last lines of ", log, ":\n",
                                            TailOfFile(log, 15)));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<std::string>> MakeEvalPathsFigure(
    const std::string& eval_csv, const std::string& steps_csv,
    const std::string& figure, const std::string& log,
    const std::string& python) {
  PONDER_RETURN_IF_ERROR(RunFigureScript(
      {python, "-c", kPlotEvalPathsScript, eval_csv, steps_csv, figure},
      "plot_eval_paths.py", log));
  return std::vector<std::string>{figure + ".png", figure + ".svg"};
}

absl::StatusOr<std::vector<std::string>> MakeFigures(
    const std::string& sweep_dir, const FigureOptions& options) {
  PONDER_ASSIGN_OR_RETURN(SweepConfig spec, ReadSweepConfig(sweep_dir));
  const SweepDirectory sweep(sweep_dir);
  std::error_code error;
  if (!fs::exists(sweep.sweep_csv(), error)) {
    return absl::FailedPreconditionError(
        absl::StrCat(sweep_dir, " has no ", kSweepCsvFile,
                     " yet: `ponder sweep` writes it"));
  }
  const std::string figures = sweep.figures();
  fs::create_directories(figures, error);
  fs::create_directories(sweep.logs(), error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create ", figures, ": ", error.message()));
  }
  if (auto env = spec.settings.find("env");
      env != spec.settings.end() && env->second == "racecar") {
    PONDER_RETURN_IF_ERROR(WriteEntropyGrids(sweep_dir, spec, options));
  }
  // The script beside the modules it imports.
  const std::string script = sweep.FigureScript("plot_sweep.py");
  PONDER_RETURN_IF_ERROR(WriteFileAtomically(script, kPlotSweepScript));
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(sweep.FigureScript("run_files.py"), kRunFilesModule));
  PONDER_RETURN_IF_ERROR(WriteFileAtomically(
      sweep.FigureScript("sweep_files.py"), kSweepFilesModule));
  PONDER_RETURN_IF_ERROR(RunFigureScript({options.python, script, sweep_dir},
                                         "plot_sweep.py", sweep.plot_log()));
  std::vector<std::string> written;
  for (const fs::directory_entry& entry :
       fs::directory_iterator(figures, error)) {
    const std::string extension = entry.path().extension().string();
    if (extension == ".png" || extension == ".svg") {
      written.push_back(entry.path().string());
    }
  }
  std::sort(written.begin(), written.end());
  return written;
}

}  // namespace ponder
