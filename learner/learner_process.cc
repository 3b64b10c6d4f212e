#include "learner/learner_process.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "budget/budget_meter.h"
#include "common/clock.h"
#include "common/json.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "learner/learner_session.h"
#include "learner/resume_point.h"
#include "learner/training_schedule.h"
#include "metrics/metrics_server.h"
#include "net/layout.h"
#include "rundir/run_lock.h"
#include "rundir/run_reader.h"
#include "rundir/run_writer.h"
#include "settings/experiment_settings.h"
#include "transport/socket.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

// config.json's record: the settings in force (the schedule, checkpoint
// interval and updates per sample resolved, so that they read back as the
// configuration of this run), the cost profile and the network.
RunConfig RunConfigOf(const ExperimentConfig& config, const WireShape& shape,
                      const std::optional<CostProfile>& profile,
                      double updates_per_sample) {
  RunConfig record;
  record.settings = config;
  record.settings.schedule = config.ResolvedSchedule();
  record.settings.checkpoint_every_seconds = config.ResolvedCheckpointEvery();
  record.settings.updates_per_sample = updates_per_sample;
  record.settings_hash = config.SettingsHash();
  if (profile.has_value()) record.cost_profile = profile->json();
  record.network = shape.network.ShapeString();
  record.parameter_count = shape.parameter_count;
  record.zeromq_version = absl::StrCat(
      ZMQ_VERSION_MAJOR, ".", ZMQ_VERSION_MINOR, ".", ZMQ_VERSION_PATCH);
  return record;
}

// A resumed run must be the same experiment: its settings agree with those
// the run recorded, and it has not finished (unless without its final
// checkpoint, which resuming writes).
absl::Status CheckResumable(const RunDirectory& directory,
                            const ExperimentConfig& settings) {
  if (RunFinished(directory.dir()) &&
      !FinishedWithoutCheckpoint(directory.dir())) {
    return absl::FailedPreconditionError(
        absl::StrCat("the run in --out=", directory.dir(),
                     " has finished; there is nothing to resume"));
  }
  PONDER_ASSIGN_OR_RETURN(const Json recorded_settings,
                          ReadRecordedSettings(directory.dir()));
  const Json wanted = SettingsToJson(settings);
  for (const auto& [name, value] : wanted.items()) {
    absl::StatusOr<const Json*> found = JsonFind(recorded_settings, name);
    const Json* before = found.ok() ? *found : nullptr;
    if (before == nullptr || *before != value) {
      return absl::FailedPreconditionError(absl::StrCat(
          "--resume: setting ", name, " is ", DumpJson(value),
          " but the run in --out=", directory.dir(), " has ",
          before == nullptr ? "none" : DumpJson(*before),
          "; resume with the run's own settings (ponder run --resume=",
          directory.dir(), " reads them)"));
    }
  }
  return absl::OkStatus();
}

// Opens the run directory, which this process has locked: a new run, or
// with --resume an existing one continued from its resume point (none yet:
// from the start), which must be this run's.
absl::StatusOr<std::unique_ptr<RunWriter>> OpenRun(
    const LearnerOptions& options, bool new_run, const RunConfig& run_config,
    TrainingSchedule* training, std::optional<proto::SessionState>* resumed) {
  const RunDirectory directory(options.out_dir);
  if (new_run) return RunWriter::Create(options.out_dir, run_config);
  std::error_code error;
  PONDER_RETURN_IF_ERROR(CheckResumable(directory, run_config.settings));
  absl::StatusOr<proto::SessionState> state =
      ReadResumePoint(directory.resume_state());
  if (!state.ok() && !absl::IsNotFound(state.status())) return state.status();
  if (!state.ok()) {
    Log(kLearnerLog, "the run has no resume point yet: it starts again");
  }
  PONDER_ASSIGN_OR_RETURN(
      std::unique_ptr<RunWriter> writer,
      RunWriter::Reopen(options.out_dir, state.ok()
                                             ? std::optional(MarkOf(*state))
                                             : std::nullopt));
  if (state.ok()) {
    PONDER_RETURN_IF_ERROR(
        training->LoadState(directory.ResumeTraining(state->number())));
    *resumed = *state;
  }
  // The reports and final checkpoint of the earlier process would describe
  // a run that goes on.
  for (const std::string& earlier : {directory.summary(), directory.budget(),
                                     directory.final_checkpoint()}) {
    std::filesystem::remove(earlier, error);
  }
  return writer;
}

// The run directory's own name, the metrics' label `run`.
std::string RunName(const std::string& out_dir) {
  std::filesystem::path path(out_dir);
  if (!path.has_filename()) path = path.parent_path();
  return path.filename().string();
}

}  // namespace

absl::Status RunLearner(const ExperimentConfig& config,
                        const LearnerOptions& options,
                        absl::FunctionRef<bool()> interrupted) {
  LearnerParts parts;
  parts.clock = RealClock::Get();
  PONDER_ASSIGN_OR_RETURN(parts.shape, WireShape::For(config));
  PONDER_ASSIGN_OR_RETURN(
      std::unique_ptr<TrainingSchedule> training,
      TrainingSchedule::Create(config, parts.shape.network,
                               parts.shape.max_episode_steps));
  parts.training = training.get();
  PONDER_ASSIGN_OR_RETURN(
      std::optional<CostProfile> profile,
      CostProfileFor(config.budget_kind, config.cost_profile));
  if (profile.has_value()) {
    PONDER_ASSIGN_OR_RETURN(
        const ChargeRates rates,
        profile->RatesFor(config.env.name,
                          Layout::For(parts.shape.network).ForwardFlops(),
                          config.n_mcts));
    parts.prices = Prices{profile->name(), rates};
  }
  // Bind first: a taken port then leaves no half-made run directory.
  PONDER_ASSIGN_OR_RETURN(
      std::unique_ptr<Socket> socket,
      Socket::Bind(options.bind, parts.shape.socket_max_bytes,
                   options.security));
  parts.socket = socket.get();
  parts.peers_authenticated = options.security.curve;
  // Bound before the run directory is made, as the socket is.
  PublishedMetrics published;
  std::unique_ptr<MetricsServer> metrics;
  if (!options.metrics_bind.empty()) {
    PONDER_ASSIGN_OR_RETURN(
        const HttpBind bind,
        ParseHttpBind(options.metrics_bind, "--metrics_bind"));
    PONDER_ASSIGN_OR_RETURN(
        metrics, MetricsServer::Start(bind, [&] { return published.Text(); }));
    parts.metrics = &published;
    Log(kLearnerLog, absl::StrCat("metrics on ", metrics->url()));
  }
  // Without --resume, or with nothing to resume, the run starts.
  std::error_code error;
  const bool new_run =
      !options.resume ||
      !std::filesystem::exists(RunDirectory(options.out_dir).config(), error);
  // A directory that cannot get the run gets no lock file either.
  if (new_run) {
    PONDER_RETURN_IF_ERROR(RunWriter::CheckNewRunDirectory(options.out_dir));
  }
  // Held until this process ends: no second learner writes the run.
  PONDER_ASSIGN_OR_RETURN(const FileLock lock,
                          LockRunDirectory(options.out_dir));
  std::optional<proto::SessionState> resumed;
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<RunWriter> writer,
                          OpenRun(options, new_run,
                                  RunConfigOf(config, parts.shape, profile,
                                              training->updates_per_sample()),
                                  training.get(), &resumed));
  parts.writer = writer.get();
  // A launcher that bound "*" learns the port from here.
  PONDER_RETURN_IF_ERROR(writer->WriteEndpoint(socket->endpoint()));

  LearnerSession session(config, options, parts, interrupted);
  published.SetConstantLabels(
      {{"run_id", absl::StrFormat("%016x", session.run_id())},
       {"run", RunName(options.out_dir)},
       {"env", config.env.Canonical()}});
  absl::Status status =
      resumed.has_value() ? session.Restore(*resumed) : absl::OkStatus();
  if (status.ok()) status = session.Begin();
  while (status.ok() && !session.done()) status = session.Step();
  if (!status.ok()) {
    Log(kLearnerLog, absl::StrCat("failed: ", status.message()));
    session.Fail();
    return status;
  }
  PONDER_RETURN_IF_ERROR(session.Finish());
  const RunStatistics& stats = session.statistics();
  Log(kLearnerLog,
      absl::StrCat(
          "done: ", stats.episodes(), " episodes, ", training->updates(),
          " updates, weights version ", session.weights_version(),
          ", overshoot ", session.overshoot_s(), " s, ", stats.bad_messages(),
          " bad messages; ",
          absl::StrFormat(
              "%.3f", static_cast<double>(training->updates()) /
                          std::max<int64_t>(training->samples_accepted(), 1)),
          " updates per sample (async target ",
          absl::StrFormat("%.3f", training->updates_per_sample()), ")"));
  return absl::OkStatus();
}

}  // namespace ponder
