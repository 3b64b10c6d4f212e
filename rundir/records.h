// The records of a run directory (docs/run_directory.md), each with the one
// function that writes it and the one that reads it back: config.json,
// progress.json, summary.json, budget.json (and budget_so_far.json, the same
// record while the run goes on), and the rows of episodes.csv and
// learner.csv.
//
//   RunSummary summary;
//   summary.episodes = 40;
//   Json json = ToJson(summary);
//   RunSummary back;
//   PONDER_RETURN_IF_ERROR(FromJson(json, &back));  // errors name the key
//
// Every record lists its fields once (records.cc), in file order, and both
// directions walk that list. episodes.csv's episode columns are the fields
// of proto::EpisodeResult (rundir/csv_rows.h).
#ifndef PONDER_RUNDIR_RECORDS_H_
#define PONDER_RUNDIR_RECORDS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "budget/budget_kind.h"
#include "budget/operation_counts.h"
#include "budget/time_ledger.h"
#include "common/json.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"

namespace ponder {

// This machine's host name, as RunProgress.host records it.
std::string ThisHost();

// "waiting_for_actors", "running", "finishing", "done", "failed".
const char* RunStateName(proto::RunState state);
absl::StatusOr<proto::RunState> ParseRunState(absl::string_view name);

// config.json: written once, when the run starts. What the run is (its
// settings, which read back as its configuration: ReadRunConfig,
// rundir/run_reader.h) and what ran it (its network, and the build and
// library versions of this binary, which ToJson adds).
struct RunConfig {
  // The run's identity, the same for each of its learner processes (each
  // has its own on the wire, proto/ponder.proto): a resume point records it,
  // so one copied in from another run is refused (RunWriter::Reopen).
  uint64_t run_id = 0;
  // Every setting as in force: the schedule, checkpoint interval and updates
  // per sample resolved, so that the settings run the same again.
  ExperimentConfig settings;
  uint64_t settings_hash = 0;  // ExperimentConfig::SettingsHash(), for actors
  // A modeled budget's cost profile as loaded, so the run records the prices
  // it was charged at; none otherwise.
  std::optional<Json> cost_profile;
  std::string network;  // NetworkConfig::ShapeString(), e.g. "4-256x2-2"
  int64_t parameter_count = 0;
  // "4.3.4": the ZeroMQ of transport/, which this library does not link.
  std::string zeromq_version;
};

// progress.json: rewritten about twice a second while the learner runs.
struct RunProgress {
  // Filled by RunWriter::WriteProgress, so that a reader tells a live run
  // from a dead one (RunLivenessOf, rundir/run_reader.h): the wall-clock
  // UNIX time of the write, and the learner's pid and host name.
  double heartbeat_unix_s = 0.0;
  int64_t pid = 0;
  std::string host;
  double time_s = 0.0;    // seconds into the budget
  double budget_s = 0.0;  // the whole budget
  BudgetKind budget_kind = BudgetKind::kWall;
  int64_t episodes = 0;
  std::optional<double> recent_mean_return;  // none before an episode ends
  double traces_per_s = 0.0;
  double updates_per_s = 0.0;
  uint64_t weights_version = 0;
  int64_t actors_joined = 0;
  int64_t actors_expected = 0;
  proto::RunState state = proto::RUN_STATE_WAITING_FOR_ACTORS;
};

// summary.json: written once, when the run ends.
// How many traces the planning rule ran per real step: the mean over every
// sample received, and the mean at each step index within an episode.
// Empty (mean 0) when read from a summary written before the rules existed.
struct TracesPerStep {
  double mean = 0.0;
  std::vector<double> by_episode_step;  // [t]: mean at episode step t
};

// The paper's final performance averages the episodes that finished in
// this last share of the budget.
inline constexpr double kFinalWindowShare = 0.15;

struct RunSummary {
  std::string env;
  int64_t n_mcts = 0;
  uint64_t seed = 0;
  Schedule schedule = Schedule::kSync;
  double budget_s = 0.0;
  BudgetKind budget_kind = BudgetKind::kWall;
  std::optional<std::string> cost_profile;  // modeled budgets
  // The paper's figure: mean return of the episodes that finished in the
  // last 15% of the budget; none if no episode did.
  std::optional<double> final_performance;
  int64_t final_window_episodes = 0;
  int64_t episodes = 0;
  int64_t unfinished_episodes = 0;
  int64_t real_steps = 0;
  int64_t traces = 0;
  TracesPerStep traces_per_step;
  int64_t updates = 0;
  uint64_t weights_version = 0;
  int64_t samples_received = 0;
  int64_t samples_dropped = 0;
  int64_t bad_messages = 0;
  double overshoot_s = 0.0;
  // Actor processes that left before the run's end (killed, lost, stopped).
  int64_t departures = 0;
  // Checkpoints that could not be written (the run went on).
  int64_t checkpoint_failures = 0;
  // Connections the CURVE handshake refused: a client key not authorised,
  // or a failed handshake (0 without keys). Their messages never arrive, so
  // they are not bad_messages.
  int64_t refused_connections = 0;
  // Updates skipped because their loss or gradient was not finite.
  int64_t skipped_updates = 0;
  bool finished = false;
};

// One process's share of the budget, or the run's total.
struct ProcessBudget {
  std::string name;  // "learner", "actor-0", ...; "total" for the sum
  // Processes that held this actor slot (1 unless replacements took it).
  int64_t processes = 1;
  CategorySeconds wall;
  CategorySeconds cpu;
  std::optional<CategorySeconds> modeled;  // modeled budgets
  OperationCounts operations;
};

// budget.json: where every process's time went; budget_so_far.json: the
// same so far, an actor's as of its last report.
struct BudgetReport {
  BudgetKind kind = BudgetKind::kWall;
  std::optional<std::string> cost_profile;  // modeled budgets
  std::optional<std::string> budget_check;  // modeled budgets
  double budget_s = 0.0;
  double elapsed_s = 0.0;
  double overshoot_s = 0.0;
  std::vector<ProcessBudget> processes;
  ProcessBudget total;
};

// A row of learner.csv: one per weights publication.
struct LearnerRow {
  double time_s = 0.0;
  int64_t updates = 0;
  double loss = 0.0;
  double value_loss = 0.0;
  double policy_loss = 0.0;
  int64_t buffer_size = 0;
  uint64_t weights_version = 0;
  int64_t samples_received = 0;
  int64_t samples_dropped = 0;
};

// A row of episodes.csv: one per finished episode.
struct EpisodeRow {
  double time_s = 0.0;
  std::string actor;
  int64_t episode = 0;
  uint64_t weights_version = 0;
  proto::EpisodeResult result;  // as the actor sent it
  // Share of the replay buffer's samples from episodes the environment
  // ended (MountainCar: that reached the goal), after this one was added.
  double replay_terminated_share = 0.0;
};

Json ToJson(const RunConfig& config);
Json ToJson(const RunProgress& progress);
Json ToJson(const RunSummary& summary);
Json ToJson(const BudgetReport& budget);
// InvalidArgument or NotFound naming the key.
absl::Status FromJson(const Json& json, RunProgress* progress);
absl::Status FromJson(const Json& json, RunSummary* summary);
absl::Status FromJson(const Json& json, BudgetReport* budget);

}  // namespace ponder

#endif  // PONDER_RUNDIR_RECORDS_H_
