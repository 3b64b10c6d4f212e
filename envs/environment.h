// The environment interface shared by every task Ponder plans in.
//
// An Environment is both the real world an actor acts in and the exact model
// its tree search plans with: `Save()` captures the complete state as a value,
// and `Restore()` puts it back so that replaying the same actions gives
// bit-identical observations and rewards.
//
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<Environment> env,
//                           MakeEnvironment({"cartpole", {}}));
//   env->Reset(/*seed=*/7);
//   Snapshot start = env->Save();
//   PONDER_ASSIGN_OR_RETURN(StepResult step, env->Step(1));
//   PONDER_RETURN_IF_ERROR(env->Restore(start));  // back to the start
//
// Environments are not thread-safe; use one per thread.
#ifndef PONDER_ENVS_ENVIRONMENT_H_
#define PONDER_ENVS_ENVIRONMENT_H_

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"

namespace ponder {

struct StepResult {
  double reward = 0.0;
  // The task ended physically (pole fell, goal reached). Search treats these
  // states as terminal.
  bool terminated = false;
  // The time limit ended the episode. Search never sees this: the time limit
  // is the agent loop's business, as in the paper's code.
  bool truncated = false;
};

// State an environment cannot hold as doubles (an environment loaded from
// outside Ponder: a plugin's bytes, a Python object). Immutable once made, so
// snapshots share it.
class SnapshotPayload {
 public:
  virtual ~SnapshotPayload() = default;
  // Bytes held, for memory accounting in the search tree.
  virtual size_t MemoryBytes() const = 0;
};

// The exact state of one environment, as a value: doubles for the built-in
// environments, a shared payload for the others. `owner` identifies the kind
// and options of environment that produced it, so a snapshot from another
// environment is refused rather than misread.
class Snapshot {
 public:
  Snapshot() = default;
  Snapshot(uint64_t owner, std::vector<double> values)
      : owner_(owner), values_(std::move(values)) {}
  Snapshot(uint64_t owner, std::shared_ptr<const SnapshotPayload> payload)
      : owner_(owner), payload_(std::move(payload)) {}

  uint64_t owner() const { return owner_; }
  const std::vector<double>& values() const { return values_; }
  // Null unless made from a payload.
  const SnapshotPayload* payload() const { return payload_.get(); }
  // Heap and inline bytes held, for memory accounting in the search tree.
  size_t MemoryBytes() const {
    return sizeof(*this) + values_.capacity() * sizeof(double) +
           (payload_ ? payload_->MemoryBytes() : 0);
  }

 private:
  uint64_t owner_ = 0;
  std::vector<double> values_;
  std::shared_ptr<const SnapshotPayload> payload_;
};

// A named scalar the environment exposes for logging (e.g. the racecar pose).
struct NamedValue {
  std::string name;
  double value;
};

// A closed range of values; an infinite end means that side is unbounded.
struct Interval {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();

  bool Contains(double value) const { return value >= low && value <= high; }
  bool operator==(const Interval&) const = default;
};

// An environment's sizes and ranges, as DescribeEnvironment (envs/registry.h)
// tells them from a configuration without building it: what sizes the
// network and the messages between actor and learner, and what the learner
// may believe of an actor's samples (transport/wire_shape.h).
struct EnvSpec {
  int observation_size = 0;
  int num_actions = 0;
  int max_episode_steps = 0;  // the time_limit() of the environment built
  // Exact bounds of what honest play observes and earns, without rounding
  // slack: one interval per observation value (the original's observation
  // space) and one for a single step's reward.
  std::vector<Interval> observation_bounds;
  Interval reward;

  bool operator==(const EnvSpec&) const = default;
};

class Environment {
 public:
  virtual ~Environment() = default;

  // Registry name, e.g. "cartpole".
  virtual std::string_view name() const = 0;
  virtual int observation_size() const = 0;
  virtual int num_actions() const = 0;
  // Step limit after which Step() reports `truncated`.
  virtual int time_limit() const = 0;

  // Starts a new episode from an initial state drawn deterministically from
  // `seed`, as the original environment's reset does.
  virtual void Reset(uint64_t seed) = 0;
  // Starts a new episode from a given initial state (cartpole: x, x_dot,
  // theta, theta_dot; mountaincar: position, velocity; racecar: ball x, y).
  // A wrong-sized or non-finite state is an InvalidArgument error.
  virtual absl::Status ResetTo(absl::Span<const double> initial_state) = 0;

  // Applies one action. An action outside [0, num_actions()) is an
  // InvalidArgument error and leaves the state unchanged. Stepping after the
  // episode ended (terminated or truncated) is a FailedPrecondition error.
  virtual absl::StatusOr<StepResult> Step(int action) = 0;

  // Writes the current observation (observation_size() values).
  virtual void Observe(absl::Span<double> out) const = 0;
  std::vector<double> Observation() const {
    std::vector<double> obs(observation_size());
    Observe(absl::MakeSpan(obs));
    return obs;
  }

  // Steps taken since the last reset.
  virtual int elapsed_steps() const = 0;

  virtual Snapshot Save() const = 0;
  // Restores a snapshot taken by an environment of the same kind and options;
  // anything else is an InvalidArgument error and leaves the state unchanged.
  virtual absl::Status Restore(const Snapshot& snapshot) = 0;

  // Extra quantities worth logging beyond the observation. Empty by default.
  virtual std::vector<NamedValue> Diagnostics() const { return {}; }
};

}  // namespace ponder

#endif  // PONDER_ENVS_ENVIRONMENT_H_
