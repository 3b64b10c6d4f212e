#include "envs/plugin_environment.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/types/span.h"
#include "common/status_macros.h"
#include "envs/options.h"
#include "envs/plugin_library.h"

namespace ponder {
namespace {

// Ceilings that keep a plugin's sizes within what Ponder's messages and
// memory can hold; anything above is a plugin's mistake.
constexpr int kMaxObservationSize = 1 << 20;
constexpr int kMaxActions = 1 << 16;
constexpr int kMaxStateSize = 1 << 16;
constexpr int kMaxDiagnostics = 256;
constexpr size_t kMaxSnapshotBytes = size_t{64} << 20;
constexpr size_t kFirstSaveCapacity = 256;

// What the plugin's entries need besides the library: the label for
// errors and the create() options.
struct PluginConfig {
  std::string label;  // "plugin:PATH"
  std::string path;
  std::string options;
  std::optional<int> time_limit;
};

absl::StatusOr<PluginConfig> ParseConfig(const EnvConfig& config) {
  PluginConfig parsed;
  parsed.label = config.name;
  parsed.path = config.name.substr(kPluginPrefix.size());
  if (parsed.path.empty()) {
    return absl::InvalidArgumentError(
        "plugin: needs the path of the plugin's library, e.g. "
        "plugin:./catch.so");
  }
  PONDER_RETURN_IF_ERROR(CheckOptionNames(config, {"options", "time_limit"}));
  if (auto it = config.options.find("options"); it != config.options.end()) {
    parsed.options = it->second;
  }
  if (config.options.contains("time_limit")) {
    PONDER_ASSIGN_OR_RETURN(parsed.time_limit,
                            IntOption(config, "time_limit", 0, /*min=*/1,
                                      /*max=*/kMaxTimeLimit));
  }
  return parsed;
}

// A fresh message buffer for one call.
struct CallError {
  ponder_env_error error;
  CallError() { error.message[0] = '\0'; }
  ponder_env_error* get() { return &error; }
  // The message, cut at the buffer's end whatever the plugin wrote.
  std::string message() {
    error.message[PONDER_ENV_MESSAGE_CAPACITY - 1] = '\0';
    return error.message[0] != '\0' ? error.message : "(no message)";
  }
};

absl::Status Broken(const std::string& label, absl::string_view function,
                    absl::string_view what) {
  return absl::InternalError(absl::StrCat(label, ": ", function, ": ", what));
}

// A call's return code as a Status, with the plugin's message.
absl::Status Checked(const std::string& label, absl::string_view function,
                     int32_t code, CallError& error) {
  if (code == PONDER_ENV_OK) return absl::OkStatus();
  const std::string text =
      absl::StrCat(label, ": ", function, ": ", error.message());
  switch (code) {
    case PONDER_ENV_INVALID_ARGUMENT:
      return absl::InvalidArgumentError(text);
    case PONDER_ENV_ERROR:
      return absl::UnknownError(text);
    default:
      return absl::UnknownError(absl::StrCat(text, " (code ", code, ")"));
  }
}

struct InstanceDeleter {
  void (*destroy)(ponder_env*);
  void operator()(ponder_env* env) const { destroy(env); }
};
using Instance = std::unique_ptr<ponder_env, InstanceDeleter>;

absl::StatusOr<Instance> Create(const PluginLibrary& library,
                                const PluginConfig& config) {
  CallError error;
  ponder_env* env = library.api().create(config.options.c_str(), error.get());
  if (env == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat(config.label, ": create(\"", config.options,
                     "\") returned no environment: ", error.message()));
  }
  return Instance(env, InstanceDeleter{library.api().destroy});
}

// What describe() tells, checked.
struct Description {
  EnvSpec spec;
  int state_size = 0;
  std::vector<std::string> diagnostic_names;
};

absl::StatusOr<Description> Describe(const PluginLibrary& library,
                                     const PluginConfig& config,
                                     const ponder_env* env) {
  const ponder_env_api& api = library.api();
  ponder_env_spec raw{};
  CallError error;
  PONDER_RETURN_IF_ERROR(Checked(config.label, "describe",
                                 api.describe(env, &raw, error.get()), error));
  auto bad = [&config](absl::string_view what) {
    return Broken(config.label, "describe", what);
  };
  auto in = [](int32_t value, int low, int high) {
    return value >= low && value <= high;
  };
  if (!in(raw.observation_size, 1, kMaxObservationSize)) {
    return bad(absl::StrCat("observation_size ", raw.observation_size,
                            " is not in [1, ", kMaxObservationSize, "]"));
  }
  if (!in(raw.num_actions, 1, kMaxActions)) {
    return bad(absl::StrCat("num_actions ", raw.num_actions, " is not in [1, ",
                            kMaxActions, "]"));
  }
  if (!in(raw.time_limit, 1, kMaxTimeLimit)) {
    return bad(absl::StrCat("time_limit ", raw.time_limit, " is not in [1, ",
                            kMaxTimeLimit, "]"));
  }
  if (!std::isfinite(raw.reward_low) || !std::isfinite(raw.reward_high) ||
      raw.reward_low > raw.reward_high) {
    return bad(absl::StrCat("the reward range [", raw.reward_low, ", ",
                            raw.reward_high, "] is not finite low <= high"));
  }
  if (raw.observation_low == nullptr || raw.observation_high == nullptr) {
    return bad("observation_low or observation_high is NULL");
  }
  if (!in(raw.state_size, 0, kMaxStateSize)) {
    return bad(absl::StrCat("state_size ", raw.state_size, " is not in [0, ",
                            kMaxStateSize, "]"));
  }
  if ((raw.state_size > 0) != (api.reset_to != nullptr)) {
    return bad(absl::StrCat("state_size is ", raw.state_size, " but reset_to ",
                            api.reset_to != nullptr ? "is given" : "is NULL"));
  }
  if (!in(raw.diagnostics_count, 0, kMaxDiagnostics)) {
    return bad(absl::StrCat("diagnostics_count ", raw.diagnostics_count,
                            " is not in [0, ", kMaxDiagnostics, "]"));
  }
  if (raw.diagnostics_count > 0 &&
      (api.diagnostics == nullptr || raw.diagnostic_names == nullptr)) {
    return bad(absl::StrCat("diagnostics_count is ", raw.diagnostics_count,
                            " but diagnostics or diagnostic_names is NULL"));
  }
  Description description;
  description.state_size = raw.state_size;
  for (int i = 0; i < raw.diagnostics_count; ++i) {
    const char* name = raw.diagnostic_names[i];
    if (name == nullptr || name[0] == '\0') {
      return bad(absl::StrCat("diagnostic_names[", i, "] is empty"));
    }
    description.diagnostic_names.emplace_back(name);
  }
  EnvSpec& spec = description.spec;
  spec.observation_size = raw.observation_size;
  spec.num_actions = raw.num_actions;
  spec.max_episode_steps = config.time_limit.value_or(raw.time_limit);
  spec.reward = {raw.reward_low, raw.reward_high};
  for (int i = 0; i < raw.observation_size; ++i) {
    const Interval bounds{raw.observation_low[i], raw.observation_high[i]};
    // NaN fails both comparisons.
    if (!(bounds.low <= bounds.high) || bounds.low == INFINITY ||
        bounds.high == -INFINITY) {
      return bad(absl::StrCat("observation bounds ", i, " [", bounds.low, ", ",
                              bounds.high, "] are not low <= high"));
    }
    spec.observation_bounds.push_back(bounds);
  }
  return description;
}

// A plugin's saved bytes with Ponder's own bookkeeping of the episode; or,
// saved in a failed state, the failure.
class PluginState final : public SnapshotPayload {
 public:
  PluginState(std::vector<uint8_t> bytes, int steps, bool done)
      : bytes(std::move(bytes)), steps(steps), done(done) {}
  explicit PluginState(absl::Status failure) : failure(std::move(failure)) {}

  size_t MemoryBytes() const override {
    return sizeof(*this) + bytes.capacity();
  }

  const std::vector<uint8_t> bytes;
  const int steps = 0;
  const bool done = false;
  const absl::Status failure;
};

class PluginEnvironment final : public Environment {
 public:
  PluginEnvironment(std::shared_ptr<const PluginLibrary> library,
                    PluginConfig config, Instance instance,
                    Description description, uint64_t owner)
      : library_(std::move(library)),
        api_(library_->api()),
        config_(std::move(config)),
        instance_(std::move(instance)),
        description_(std::move(description)),
        owner_(owner),
        observation_(description_.spec.observation_size, 0.0),
        save_buffer_(kFirstSaveCapacity) {}

  std::string_view name() const override { return config_.label; }
  int observation_size() const override {
    return description_.spec.observation_size;
  }
  int num_actions() const override { return description_.spec.num_actions; }
  int time_limit() const override {
    return description_.spec.max_episode_steps;
  }
  int elapsed_steps() const override { return steps_; }

  void Reset(uint64_t seed) override {
    CallError error;
    const int32_t code = api_.reset(instance_.get(), seed, error.get());
    Settle(code == PONDER_ENV_OK
               ? absl::OkStatus()
               : Checked(config_.label, absl::StrCat("reset(seed=", seed, ")"),
                         code, error),
           "reset");
  }

  absl::Status ResetTo(absl::Span<const double> state) override {
    const int size = description_.state_size;
    if (api_.reset_to == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat(config_.label,
                       ": the plugin cannot reset to a given state (its "
                       "reset_to is NULL)"));
    }
    if (state.size() != static_cast<size_t>(size)) {
      return absl::InvalidArgumentError(
          absl::StrCat(config_.label, ": initial state needs ", size,
                       " values, got ", state.size()));
    }
    for (size_t i = 0; i < state.size(); ++i) {
      if (!std::isfinite(state[i])) {
        return absl::InvalidArgumentError(absl::StrCat(
            config_.label, ": initial state value ", i, " is not finite"));
      }
    }
    CallError error;
    absl::Status status = Checked(
        config_.label, "reset_to",
        api_.reset_to(instance_.get(), state.data(), size, error.get()), error);
    Settle(std::move(status), "reset_to");
    return fault_;
  }

  absl::StatusOr<StepResult> Step(int action) override {
    PONDER_RETURN_IF_ERROR(fault_);
    if (done_) {
      return absl::FailedPreconditionError(absl::StrCat(
          config_.label, ": step after the episode ended (reset first)"));
    }
    if (action < 0 || action >= num_actions()) {
      return absl::InvalidArgumentError(absl::StrCat(config_.label, ": action ",
                                                     action, " outside [0, ",
                                                     num_actions(), ")"));
    }
    double reward = NAN;
    int32_t terminated = -1;
    CallError error;
    fault_ = Checked(
        config_.label, "step",
        api_.step(instance_.get(), action, &reward, &terminated, error.get()),
        error);
    if (fault_.ok() && terminated != 0 && terminated != 1) {
      fault_ =
          Broken(config_.label, "step",
                 absl::StrCat("set terminated to ", terminated, " (0 or 1)"));
    }
    if (fault_.ok() && !description_.spec.reward.Contains(reward)) {
      fault_ = Broken(
          config_.label, "step",
          absl::StrCat("reward ", reward, " is outside the declared range [",
                       description_.spec.reward.low, ", ",
                       description_.spec.reward.high, "]"));
    }
    if (fault_.ok()) fault_ = Refresh("step");
    PONDER_RETURN_IF_ERROR(fault_);
    ++steps_;
    StepResult result{.reward = reward, .terminated = terminated == 1};
    result.truncated = steps_ >= time_limit();
    done_ = result.terminated || result.truncated;
    return result;
  }

  void Observe(absl::Span<double> out) const override {
    std::copy(observation_.begin(), observation_.end(), out.begin());
  }

  Snapshot Save() const override {
    if (!fault_.ok()) {
      return Snapshot(owner_, std::make_shared<const PluginState>(fault_));
    }
    size_t size = 0;
    CallError error;
    int32_t code = api_.save(instance_.get(), save_buffer_.data(),
                             save_buffer_.size(), &size, error.get());
    if (code == PONDER_ENV_BUFFER_TOO_SMALL && size > save_buffer_.size() &&
        size <= kMaxSnapshotBytes) {
      save_buffer_.resize(size);
      error = CallError();
      code = api_.save(instance_.get(), save_buffer_.data(),
                       save_buffer_.size(), &size, error.get());
    }
    if (code == PONDER_ENV_BUFFER_TOO_SMALL) {
      fault_ = Broken(config_.label, "save",
                      absl::StrCat("asks for ", size, " bytes (buffer ",
                                   save_buffer_.size(), ", at most ",
                                   kMaxSnapshotBytes, ")"));
    } else {
      fault_ = Checked(config_.label, "save", code, error);
    }
    if (fault_.ok() && size > save_buffer_.size()) {
      fault_ = Broken(config_.label, "save",
                      absl::StrCat("reports ", size,
                                   " bytes written into a "
                                   "buffer of ",
                                   save_buffer_.size()));
    }
    if (!fault_.ok()) {
      return Snapshot(owner_, std::make_shared<const PluginState>(fault_));
    }
    return Snapshot(owner_,
                    std::make_shared<const PluginState>(
                        std::vector<uint8_t>(save_buffer_.begin(),
                                             save_buffer_.begin() + size),
                        steps_, done_));
  }

  absl::Status Restore(const Snapshot& snapshot) override {
    if (snapshot.owner() != owner_ || snapshot.payload() == nullptr) {
      return absl::InvalidArgumentError(absl::StrCat(
          config_.label,
          ": snapshot comes from another environment or other options"));
    }
    // The owner is this plugin's, and only this class makes its payloads.
    const auto& state = static_cast<const PluginState&>(*snapshot.payload());
    PONDER_RETURN_IF_ERROR(state.failure);
    CallError error;
    absl::Status status =
        Checked(config_.label, "restore",
                api_.restore(instance_.get(), state.bytes.data(),
                             state.bytes.size(), error.get()),
                error);
    if (status.ok()) status = Refresh("restore");
    fault_ = status;
    PONDER_RETURN_IF_ERROR(fault_);
    steps_ = state.steps;
    done_ = state.done;
    return absl::OkStatus();
  }

  std::vector<NamedValue> Diagnostics() const override {
    const std::vector<std::string>& names = description_.diagnostic_names;
    if (names.empty() || !fault_.ok()) return {};
    std::vector<double> values(names.size(), 0.0);
    CallError error;
    fault_ = Checked(
        config_.label, "diagnostics",
        api_.diagnostics(instance_.get(), values.data(),
                         static_cast<int32_t>(values.size()), error.get()),
        error);
    if (!fault_.ok()) return {};
    std::vector<NamedValue> named;
    for (size_t i = 0; i < names.size(); ++i) {
      named.push_back({names[i], values[i]});
    }
    return named;
  }

 private:
  // Reads the observation after `after` changed the state, refusing NaN
  // and values outside the declared bounds.
  absl::Status Refresh(absl::string_view after) {
    CallError error;
    const int32_t code =
        api_.observe(instance_.get(), observation_.data(),
                     static_cast<int32_t>(observation_.size()), error.get());
    // The function's name is composed only on failure: this runs every step.
    if (code != PONDER_ENV_OK) {
      return Checked(config_.label, absl::StrCat("observe after ", after), code,
                     error);
    }
    const std::vector<Interval>& bounds = description_.spec.observation_bounds;
    for (size_t i = 0; i < observation_.size(); ++i) {
      const double value = observation_[i];
      if (bounds[i].Contains(value)) continue;
      std::fill(observation_.begin(), observation_.end(), 0.0);
      return Broken(
          config_.label, absl::StrCat("observe after ", after),
          std::isnan(value)
              ? absl::StrCat("observation value ", i, " is NaN")
              : absl::StrCat("observation value ", i, " is ", value,
                             ", outside its declared bounds [", bounds[i].low,
                             ", ", bounds[i].high, "]"));
    }
    return absl::OkStatus();
  }

  // Ends a reset: a new episode on success, the failed state otherwise.
  void Settle(absl::Status status, absl::string_view what) {
    if (status.ok()) status = Refresh(what);
    fault_ = std::move(status);
    steps_ = 0;
    done_ = false;
  }

  const std::shared_ptr<const PluginLibrary> library_;
  const ponder_env_api& api_;
  const PluginConfig config_;
  const Instance instance_;
  const Description description_;
  const uint64_t owner_;
  std::vector<double> observation_;
  int steps_ = 0;
  bool done_ = false;
  // Set by a failed call; Reset(), Save() and Diagnostics() cannot return
  // it, so the next call that can does.
  mutable absl::Status fault_;
  mutable std::vector<uint8_t> save_buffer_;
};

struct Loaded {
  std::shared_ptr<const PluginLibrary> library;
  PluginConfig config;
  Instance instance;
  Description description;
};

absl::StatusOr<Loaded> Load(const EnvConfig& env_config) {
  PONDER_ASSIGN_OR_RETURN(PluginConfig config, ParseConfig(env_config));
  PONDER_ASSIGN_OR_RETURN(std::shared_ptr<const PluginLibrary> library,
                          PluginLibrary::Load(config.path));
  PONDER_ASSIGN_OR_RETURN(Instance instance, Create(*library, config));
  PONDER_ASSIGN_OR_RETURN(Description description,
                          Describe(*library, config, instance.get()));
  return Loaded{std::move(library), std::move(config), std::move(instance),
                std::move(description)};
}

}  // namespace

bool IsPluginName(std::string_view name) {
  return name.starts_with(kPluginPrefix);
}

absl::StatusOr<std::unique_ptr<Environment>> MakePluginEnvironment(
    const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(Loaded loaded, Load(config));
  // Snapshots belong to this library build, options and time limit.
  const uint64_t owner = SnapshotOwner(
      {config.name,
       {{"options", loaded.config.options},
        {"time_limit", absl::StrCat(loaded.description.spec.max_episode_steps)},
        {"file_hash", loaded.library->file_hash()}}});
  return std::make_unique<PluginEnvironment>(
      std::move(loaded.library), std::move(loaded.config),
      std::move(loaded.instance), std::move(loaded.description), owner);
}

absl::StatusOr<EnvSpec> DescribePluginEnvironment(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(Loaded loaded, Load(config));
  return loaded.description.spec;
}

absl::StatusOr<std::string> PluginFileHash(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(PluginConfig parsed, ParseConfig(config));
  PONDER_ASSIGN_OR_RETURN(std::shared_ptr<const PluginLibrary> library,
                          PluginLibrary::Load(parsed.path));
  return library->file_hash();
}

}  // namespace ponder
