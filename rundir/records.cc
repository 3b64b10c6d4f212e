#include "rundir/records.h"

#include <unistd.h>

#include <string>
#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "common/build_info.h"
#include "common/status_macros.h"
#include "settings/experiment_settings.h"

namespace ponder {
namespace {

// Each record's fields, once, in file order. `visit(key, field)` is called
// for every field, and the same list writes and reads the record. A field
// added after files were first written is visited with kAddedLater: a file
// written before has no such key, and reading it leaves the default.

enum class Key { kRequired, kAddedLater };
constexpr Key kAddedLater = Key::kAddedLater;

template <typename Self, typename Visit>
void ProgressFields(Self& p, Visit&& visit) {
  visit("heartbeat_unix_s", p.heartbeat_unix_s);
  visit("pid", p.pid);
  visit("host", p.host);
  visit("time_s", p.time_s);
  visit("budget_s", p.budget_s);
  visit("budget_kind", p.budget_kind);
  visit("episodes", p.episodes);
  visit("recent_mean_return", p.recent_mean_return);
  visit("traces_per_s", p.traces_per_s);
  visit("updates_per_s", p.updates_per_s);
  visit("weights_version", p.weights_version);
  visit("actors_joined", p.actors_joined);
  visit("actors_expected", p.actors_expected);
  visit("state", p.state);
}

template <typename Self, typename Visit>
void SummaryFields(Self& s, Visit&& visit) {
  visit("env", s.env);
  visit("n_mcts", s.n_mcts);
  visit("seed", s.seed);
  visit("schedule", s.schedule);
  visit("budget_s", s.budget_s);
  visit("budget_kind", s.budget_kind);
  visit("cost_profile", s.cost_profile);
  visit("final_performance", s.final_performance);
  visit("final_window_episodes", s.final_window_episodes);
  visit("episodes", s.episodes);
  visit("unfinished_episodes", s.unfinished_episodes);
  visit("real_steps", s.real_steps);
  visit("traces", s.traces);
  // A summary from before the planning rules has none: every step ran
  // n_mcts traces, which the reader knows from config.json.
  visit("traces_per_step", s.traces_per_step, kAddedLater);
  visit("updates", s.updates);
  visit("weights_version", s.weights_version);
  visit("samples_received", s.samples_received);
  visit("samples_dropped", s.samples_dropped);
  visit("bad_messages", s.bad_messages);
  visit("overshoot_s", s.overshoot_s);
  visit("departures", s.departures);
  visit("checkpoint_failures", s.checkpoint_failures);
  visit("refused_connections", s.refused_connections, kAddedLater);
  visit("skipped_updates", s.skipped_updates);
  visit("finished", s.finished);
}

template <typename Self, typename Visit>
void TracesPerStepFields(Self& t, Visit&& visit) {
  visit("mean", t.mean);
  visit("by_episode_step", t.by_episode_step);
}

template <typename Self, typename Visit>
void BudgetFields(Self& b, Visit&& visit) {
  visit("kind", b.kind);
  visit("cost_profile", b.cost_profile);
  visit("budget_check", b.budget_check);
  visit("budget_s", b.budget_s);
  visit("elapsed_s", b.elapsed_s);
  visit("overshoot_s", b.overshoot_s);
  visit("processes", b.processes);
  visit("total", b.total);
}

template <typename Self, typename Visit>
void ProcessFields(Self& p, Visit&& visit) {
  visit("name", p.name);
  visit("processes", p.processes);
  visit("wall", p.wall);
  visit("cpu", p.cpu);
  visit("modeled", p.modeled);
  visit("operations", p.operations);
}

template <typename Self, typename Visit>
void CountFields(Self& c, Visit&& visit) {
  visit("traces", c.traces);
  visit("path_steps", c.path_steps);
  visit("model_steps", c.model_steps);
  visit("evaluations", c.evaluations);
  visit("real_steps", c.real_steps);
  visit("episodes", c.episodes);
  visit("updates", c.updates);
  visit("update_samples", c.update_samples);
  visit("training_calls", c.training_calls);
}

// Writing: each value type's JSON.

Json Encode(double value) { return value; }
Json Encode(int64_t value) { return value; }
Json Encode(uint64_t value) { return value; }
Json Encode(bool value) { return value; }
Json Encode(const std::string& value) { return value; }
Json Encode(BudgetKind kind) { return BudgetKindName(kind); }
Json Encode(Schedule schedule) { return ScheduleName(schedule); }
Json Encode(proto::RunState state) { return RunStateName(state); }
Json Encode(const CategorySeconds& seconds);
Json Encode(const OperationCounts& counts);
Json Encode(const ProcessBudget& process);
Json Encode(const TracesPerStep& traces);
template <typename T>
Json Encode(const std::optional<T>& value) {
  return value.has_value() ? Encode(*value) : Json();
}
template <typename T>
Json Encode(const std::vector<T>& values) {
  Json array = Json::array();
  for (const T& value : values) array.push_back(Encode(value));
  return array;
}

template <typename Record, typename FieldList>
Json EncodeRecord(const Record& record, FieldList fields) {
  Json json = Json::object();
  fields(record, [&json](const char* key, const auto& field,
                         Key = Key::kRequired) { json[key] = Encode(field); });
  return json;
}

Json Encode(const CategorySeconds& seconds) {
  Json json = Json::object();
  for (int i = 0; i < kNumTimeCategories; ++i) {
    json[TimeCategoryName(static_cast<TimeCategory>(i))] = seconds.seconds[i];
  }
  json["total"] = seconds.Total();
  return json;
}

Json Encode(const OperationCounts& counts) {
  return EncodeRecord(counts, [](auto& c, auto&& v) { CountFields(c, v); });
}

Json Encode(const ProcessBudget& process) {
  return EncodeRecord(process, [](auto& p, auto&& v) { ProcessFields(p, v); });
}

Json Encode(const TracesPerStep& traces) {
  return EncodeRecord(traces,
                      [](auto& t, auto&& v) { TracesPerStepFields(t, v); });
}

// Reading: each value type from the JSON at `key` of an object. Errors name
// the key path (nested records prefix their own key).

template <typename T>
absl::Status Decode(const Json& object, const std::string& key, T* out) {
  PONDER_ASSIGN_OR_RETURN(*out, JsonGet<T>(object, key));
  return absl::OkStatus();
}

// A name at `key`, turned into its enum by `parse` (ParseBudgetKind, ...).
template <typename Enum, typename Parse>
absl::Status DecodeName(const Json& object, const std::string& key, Parse parse,
                        Enum* out) {
  PONDER_ASSIGN_OR_RETURN(std::string name, JsonGet<std::string>(object, key));
  absl::StatusOr<Enum> value = parse(name);
  if (!value.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("key '", key, "': ", value.status().message()));
  }
  *out = *value;
  return absl::OkStatus();
}

absl::Status Decode(const Json& object, const std::string& key,
                    BudgetKind* out) {
  return DecodeName(object, key, ParseBudgetKind, out);
}

absl::Status Decode(const Json& object, const std::string& key, Schedule* out) {
  return DecodeName(object, key, ParseSchedule, out);
}

absl::Status Decode(const Json& object, const std::string& key,
                    proto::RunState* out) {
  return DecodeName(object, key, ParseRunState, out);
}

absl::Status Decode(const Json& object, const std::string& key,
                    CategorySeconds* out);
absl::Status Decode(const Json& object, const std::string& key,
                    OperationCounts* out);
absl::Status Decode(const Json& object, const std::string& key,
                    ProcessBudget* out);
absl::Status Decode(const Json& object, const std::string& key,
                    TracesPerStep* out);
absl::Status Decode(const Json& object, const std::string& key,
                    std::vector<double>* out);

template <typename T>
absl::Status Decode(const Json& object, const std::string& key,
                    std::optional<T>* out) {
  PONDER_ASSIGN_OR_RETURN(const Json* value, JsonFind(object, key));
  if (value->is_null()) {
    out->reset();
    return absl::OkStatus();
  }
  T present{};
  PONDER_RETURN_IF_ERROR(Decode(object, key, &present));
  *out = std::move(present);
  return absl::OkStatus();
}

absl::Status Decode(const Json& object, const std::string& key,
                    std::vector<ProcessBudget>* out);

// Reads every field of a record from `json`; a nested record's errors are
// prefixed with `where`.
template <typename Record, typename FieldList>
absl::Status DecodeRecord(const Json& json, const std::string& where,
                          FieldList fields, Record* record) {
  if (!json.is_object()) {
    return absl::InvalidArgumentError(
        where.empty() ? "not a JSON object"
                      : absl::StrCat("key '", where, "' is not an object"));
  }
  absl::Status status;
  fields(*record, [&](const char* key, auto& field, Key kind = Key::kRequired) {
    if (!status.ok()) return;
    if (kind == Key::kAddedLater && !json.contains(key)) return;
    status = Decode(json, key, &field);
  });
  if (!status.ok() && !where.empty()) {
    return absl::Status(status.code(),
                        absl::StrCat("in '", where, "': ", status.message()));
  }
  return status;
}

absl::Status Decode(const Json& object, const std::string& key,
                    CategorySeconds* out) {
  PONDER_RETURN_IF_ERROR(JsonGetObject(object, key).status());
  for (int i = 0; i < kNumTimeCategories; ++i) {
    const char* name = TimeCategoryName(static_cast<TimeCategory>(i));
    PONDER_ASSIGN_OR_RETURN(out->seconds[i],
                            JsonGet<double>(object, {key, name}));
  }
  return absl::OkStatus();
}

absl::Status Decode(const Json& object, const std::string& key,
                    OperationCounts* out) {
  PONDER_ASSIGN_OR_RETURN(const Json* json, JsonGetObject(object, key));
  return DecodeRecord(
      *json, key, [](auto& c, auto&& v) { CountFields(c, v); }, out);
}

absl::Status Decode(const Json& object, const std::string& key,
                    ProcessBudget* out) {
  PONDER_ASSIGN_OR_RETURN(const Json* json, JsonGetObject(object, key));
  return DecodeRecord(
      *json, key, [](auto& p, auto&& v) { ProcessFields(p, v); }, out);
}

absl::Status Decode(const Json& object, const std::string& key,
                    TracesPerStep* out) {
  PONDER_ASSIGN_OR_RETURN(const Json* json, JsonGetObject(object, key));
  return DecodeRecord(
      *json, key, [](auto& t, auto&& v) { TracesPerStepFields(t, v); }, out);
}

absl::Status Decode(const Json& object, const std::string& key,
                    std::vector<double>* out) {
  PONDER_ASSIGN_OR_RETURN(const Json* array, JsonGetArray(object, key));
  out->assign(array->size(), 0.0);
  for (size_t i = 0; i < array->size(); ++i) {
    PONDER_ASSIGN_OR_RETURN(
        (*out)[i], JsonAs<double>((*array)[i], absl::StrCat(key, "[", i, "]")));
  }
  return absl::OkStatus();
}

absl::Status Decode(const Json& object, const std::string& key,
                    std::vector<ProcessBudget>* out) {
  PONDER_ASSIGN_OR_RETURN(const Json* array, JsonGetArray(object, key));
  out->assign(array->size(), ProcessBudget());
  for (size_t i = 0; i < array->size(); ++i) {
    PONDER_RETURN_IF_ERROR(DecodeRecord(
        (*array)[i], absl::StrCat(key, "[", i, "]"),
        [](auto& p, auto&& v) { ProcessFields(p, v); }, &(*out)[i]));
  }
  return absl::OkStatus();
}

constexpr proto::RunState kRunStates[] = {
    proto::RUN_STATE_WAITING_FOR_ACTORS, proto::RUN_STATE_RUNNING,
    proto::RUN_STATE_FINISHING, proto::RUN_STATE_DONE, proto::RUN_STATE_FAILED};

}  // namespace

std::string ThisHost() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "";
  return name;
}

const char* RunStateName(proto::RunState state) {
  switch (state) {
    case proto::RUN_STATE_WAITING_FOR_ACTORS:
      return "waiting_for_actors";
    case proto::RUN_STATE_RUNNING:
      return "running";
    case proto::RUN_STATE_FINISHING:
      return "finishing";
    case proto::RUN_STATE_DONE:
      return "done";
    case proto::RUN_STATE_FAILED:
      return "failed";
    default:
      return "unknown";
  }
}

absl::StatusOr<proto::RunState> ParseRunState(absl::string_view name) {
  for (proto::RunState state : kRunStates) {
    if (name == RunStateName(state)) return state;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown run state '", name, "'"));
}

Json ToJson(const RunConfig& config) {
  Json json = Json::object();
  json["run_id"] = absl::StrCat(absl::Hex(config.run_id, absl::kZeroPad16));
  json["settings"] = SettingsToJson(config.settings);
  json["settings_hash"] =
      absl::StrCat(absl::Hex(config.settings_hash, absl::kZeroPad16));
  json["cost_profile"] = config.cost_profile.value_or(Json());
  json["network"] = config.network;
  json["parameter_count"] = config.parameter_count;
#ifdef NDEBUG
  constexpr bool kAssertions = false;
#else
  constexpr bool kAssertions = true;
#endif
  json["build"] = {{"compiler", __VERSION__},
                   {"flags", build_info::kCompilerFlags},
                   {"build_type", build_info::kBuildType},
                   {"git_revision", build_info::kGitRevision},
                   {"assertions", kAssertions}};
  json["versions"] = {
      {"ponder", build_info::kVersion},
      {"protocol", static_cast<int>(proto::PROTOCOL_VERSION_CURRENT)},
      {"protobuf", GOOGLE_PROTOBUF_VERSION},
      {"zeromq", config.zeromq_version}};
  return json;
}

Json ToJson(const RunProgress& progress) {
  return EncodeRecord(progress,
                      [](auto& p, auto&& v) { ProgressFields(p, v); });
}

Json ToJson(const RunSummary& summary) {
  return EncodeRecord(summary, [](auto& s, auto&& v) { SummaryFields(s, v); });
}

Json ToJson(const BudgetReport& budget) {
  return EncodeRecord(budget, [](auto& b, auto&& v) { BudgetFields(b, v); });
}

absl::Status FromJson(const Json& json, RunProgress* progress) {
  return DecodeRecord(
      json, "", [](auto& p, auto&& v) { ProgressFields(p, v); }, progress);
}

absl::Status FromJson(const Json& json, RunSummary* summary) {
  return DecodeRecord(
      json, "", [](auto& s, auto&& v) { SummaryFields(s, v); }, summary);
}

absl::Status FromJson(const Json& json, BudgetReport* budget) {
  return DecodeRecord(
      json, "", [](auto& b, auto&& v) { BudgetFields(b, v); }, budget);
}

}  // namespace ponder
