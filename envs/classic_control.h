// The bookkeeping shared by the closed-form environments (cartpole,
// mountaincar, acrobot), so each of them only states its dynamics.
//
// The observation is the full float64 state unless the subclass observes
// something else (acrobot: cosines and sines of its angles): then it sets
// M, the observation's size, and overrides Observe. A snapshot holds the state,
// the step counter and the done flag, so a restored environment also knows when
// its episode ends. A subclass supplies name(), num_actions(), the seeded
// initial state and the step dynamics:
//
//   class CartPole final : public ClassicControlEnvironment<4> {
//     State InitialState(std::mt19937_64* rng) const override;
//     StepResult Advance(int action, State* state) const override;
//   };
#ifndef PONDER_ENVS_CLASSIC_CONTROL_H_
#define PONDER_ENVS_CLASSIC_CONTROL_H_

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/types/span.h"
#include "envs/environment.h"

namespace ponder {

template <int N, int M = N>
class ClassicControlEnvironment : public Environment {
 public:
  using State = std::array<double, N>;
  static constexpr int kObservationSize = M;

  int observation_size() const final { return M; }
  int time_limit() const final { return time_limit_; }
  int elapsed_steps() const final { return steps_; }

  void Reset(uint64_t seed) final {
    std::mt19937_64 rng(seed);
    Start(InitialState(&rng));
  }

  absl::Status ResetTo(absl::Span<const double> initial_state) final {
    if (initial_state.size() != N) {
      return absl::InvalidArgumentError(
          absl::StrCat(label(), ": initial state needs ", N, " values, got ",
                       initial_state.size()));
    }
    State state;
    for (int i = 0; i < N; ++i) {
      if (!std::isfinite(initial_state[i])) {
        return absl::InvalidArgumentError(absl::StrCat(
            label(), ": initial state value ", i, " is not finite"));
      }
      state[i] = initial_state[i];
    }
    Start(state);
    return absl::OkStatus();
  }

  absl::StatusOr<StepResult> Step(int action) final {
    if (done_) {
      return absl::FailedPreconditionError(absl::StrCat(
          label(), ": step after the episode ended (reset first)"));
    }
    if (action < 0 || action >= num_actions()) {
      return absl::InvalidArgumentError(absl::StrCat(
          label(), ": action ", action, " outside [0, ", num_actions(), ")"));
    }
    StepResult result = Advance(action, &state_);
    ++steps_;
    result.truncated = steps_ >= time_limit_;
    done_ = result.terminated || result.truncated;
    return result;
  }

  // The state itself; a subclass that observes something else (M != N)
  // overrides this.
  void Observe(absl::Span<double> out) const override {
    if constexpr (M == N) {
      for (int i = 0; i < N; ++i) out[i] = state_[i];
    }
  }

  Snapshot Save() const final {
    std::vector<double> values(state_.begin(), state_.end());
    values.push_back(steps_);
    values.push_back(done_ ? 1.0 : 0.0);
    return Snapshot(owner_, std::move(values));
  }

  absl::Status Restore(const Snapshot& snapshot) final {
    if (snapshot.owner() != owner_) {
      return absl::InvalidArgumentError(absl::StrCat(
          label(),
          ": snapshot comes from another environment or other options"));
    }
    const std::vector<double>& values = snapshot.values();
    if (values.size() != N + 2 || !(values[N] >= 0) ||
        !(values[N] <= time_limit_) || values[N] != std::trunc(values[N]) ||
        (values[N + 1] != 0.0 && values[N + 1] != 1.0)) {
      return absl::InvalidArgumentError(
          absl::StrCat(label(), ": malformed snapshot"));
    }
    for (int i = 0; i < N; ++i) state_[i] = values[i];
    steps_ = static_cast<int>(values[N]);
    done_ = values[N + 1] != 0.0;
    return absl::OkStatus();
  }

 protected:
  // `owner` tags snapshots: SnapshotOwner() of the resolved options.
  ClassicControlEnvironment(int time_limit, uint64_t owner)
      : time_limit_(time_limit), owner_(owner) {}

  const State& state() const { return state_; }

  // The original's reset distribution, drawn from `rng`.
  virtual State InitialState(std::mt19937_64* rng) const = 0;
  // Applies a valid `action` to `state`; sets reward and terminated.
  virtual StepResult Advance(int action, State* state) const = 0;

 private:
  // name() for absl::StrCat, which does not take std::string_view here.
  absl::string_view label() const {
    return absl::string_view(name().data(), name().size());
  }

  void Start(const State& state) {
    state_ = state;
    steps_ = 0;
    done_ = false;
  }

  const int time_limit_;
  const uint64_t owner_;
  // Before the first reset an environment rests at the zero state.
  State state_{};
  int steps_ = 0;
  bool done_ = false;
};

}  // namespace ponder

#endif  // PONDER_ENVS_CLASSIC_CONTROL_H_
