// Small deterministic MDPs with known answers, as Environments, for tests of
// the search and the episode player.
//
//   ToyMdp chain = ChainMdp(/*length=*/5);  // only the far end pays
//   chain.Reset(0);
//   absl::StatusOr<StepResult> step = chain.Step(kChainRight);
//
// The observation is the state index; Save/Restore capture state and step
// count. Each state is a row of (next state, reward) per action, and next
// state -1 means the step terminates.
#ifndef PONDER_TESTS_TESTING_TOY_MDP_H_
#define PONDER_TESTS_TESTING_TOY_MDP_H_

#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "envs/environment.h"

namespace ponder {

struct ToyTransition {
  int next = -1;  // -1: terminated
  double reward = 0.0;
};

class ToyMdp final : public Environment {
 public:
  // transitions[s][a]; every row must have the same number of actions.
  explicit ToyMdp(std::vector<std::vector<ToyTransition>> transitions,
                  int time_limit = 1000000)
      : transitions_(std::move(transitions)), time_limit_(time_limit) {}

  std::string_view name() const override { return "toy"; }
  int observation_size() const override { return 1; }
  int num_actions() const override {
    return static_cast<int>(transitions_[0].size());
  }
  int time_limit() const override { return time_limit_; }
  void Reset(uint64_t seed) override {
    state_ = 0;
    steps_ = 0;
    ended_ = false;
  }
  absl::Status ResetTo(absl::Span<const double> initial_state) override {
    if (initial_state.size() != 1) {
      return absl::InvalidArgumentError("toy: one state value expected");
    }
    state_ = static_cast<int>(initial_state[0]);
    steps_ = 0;
    ended_ = false;
    return absl::OkStatus();
  }
  absl::StatusOr<StepResult> Step(int action) override {
    if (action < 0 || action >= num_actions()) {
      return absl::InvalidArgumentError(absl::StrCat("toy: action ", action));
    }
    if (ended_) return absl::FailedPreconditionError("toy: episode ended");
    const ToyTransition& t = transitions_[state_][action];
    StepResult result;
    result.reward = t.reward;
    result.terminated = t.next < 0;
    ++steps_;
    result.truncated = !result.terminated && steps_ >= time_limit_;
    ended_ = result.terminated || result.truncated;
    if (!result.terminated) state_ = t.next;
    return result;
  }
  void Observe(absl::Span<double> out) const override { out[0] = state_; }
  int elapsed_steps() const override { return steps_; }
  Snapshot Save() const override {
    return Snapshot(kOwner, {static_cast<double>(state_),
                             static_cast<double>(steps_), ended_ ? 1.0 : 0.0});
  }
  absl::Status Restore(const Snapshot& snapshot) override {
    if (snapshot.owner() != kOwner || snapshot.values().size() != 3) {
      return absl::InvalidArgumentError("toy: foreign snapshot");
    }
    state_ = static_cast<int>(snapshot.values()[0]);
    steps_ = static_cast<int>(snapshot.values()[1]);
    ended_ = snapshot.values()[2] != 0.0;
    return absl::OkStatus();
  }

 private:
  static constexpr uint64_t kOwner = 0x70e;
  std::vector<std::vector<ToyTransition>> transitions_;
  int time_limit_;
  int state_ = 0;
  int steps_ = 0;
  bool ended_ = false;
};

// Actions of ChainMdp.
inline constexpr int kChainQuit = 0;   // terminates, reward 0
inline constexpr int kChainBack = 1;   // back to state 0, reward 0
inline constexpr int kChainRight = 2;  // one state on; the last step pays 1

// States 0 .. length-1; stepping right from the last state terminates with
// reward 1. Nothing else pays, so a zero value function gives no hint.
inline ToyMdp ChainMdp(int length) {
  std::vector<std::vector<ToyTransition>> rows;
  for (int s = 0; s < length; ++s) {
    const bool last = s == length - 1;
    rows.push_back(
        {{-1, 0.0}, {0, 0.0}, {last ? -1 : s + 1, last ? 1.0 : 0.0}});
  }
  return ToyMdp(std::move(rows));
}

// Actions of TrapMdp at the start.
inline constexpr int kTrapGreedy = 0;   // pays 1 now, then 3 steps of -1
inline constexpr int kTrapPatient = 1;  // pays 0 now, then 0.5

// From state 0, the greedy action earns +1 and leads into a corridor where
// every action costs 1 for three steps (total -2); the patient action earns
// 0 and then 0.5 (total 0.5).
inline ToyMdp TrapMdp() {
  return ToyMdp({
      {{1, 1.0}, {4, 0.0}},    // 0: start
      {{2, -1.0}, {2, -1.0}},  // 1-3: the corridor
      {{3, -1.0}, {3, -1.0}},
      {{-1, -1.0}, {-1, -1.0}},
      {{-1, 0.5}, {-1, 0.5}},  // 4: the patient reward
  });
}

// A loop that never terminates: every action stays in state 0 and pays 0.
inline ToyMdp EndlessMdp(int num_actions) {
  return ToyMdp({std::vector<ToyTransition>(num_actions, {0, 0.0})});
}

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_TOY_MDP_H_
