// Replays every step of the gym reference episodes (../shared/reference/) and
// demands bit-identical states, rewards and flags.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "common/file_util.h"
#include "envs/registry.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

struct ReferenceStep {
  int action;
  std::vector<double> state;
  double reward;
  bool terminated;
};

struct ReferenceEpisode {
  std::string env_id;
  int index;
  std::vector<double> initial_state;
  std::vector<ReferenceStep> steps;
};

// strtod reads C99 hex floats exactly.
double ParseDouble(const std::string& token) {
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "bad number '" << token << "'";
  return value;
}

std::vector<ReferenceEpisode> ReadReference(const std::string& file,
                                            int state_size) {
  const std::string path =
      std::string(PONDER_SHARED_DIR) + "/reference/" + file;
  absl::StatusOr<std::string> text = ReadFile(path);
  // A missing reference folder must fail, never skip: parity is the point.
  EXPECT_TRUE(text.ok()) << text.status();
  if (!text.ok()) return {};
  std::istringstream lines(*text);
  std::vector<ReferenceEpisode> episodes;
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    std::istringstream header(line);
    ReferenceEpisode episode;
    int n_steps = 0;
    header >> episode.env_id >> episode.index >> n_steps;
    std::string token;
    while (header >> token) episode.initial_state.push_back(ParseDouble(token));
    EXPECT_EQ(episode.initial_state.size(), static_cast<size_t>(state_size))
        << line;
    for (int t = 0; t < n_steps && std::getline(lines, line); ++t) {
      std::istringstream fields(line);
      ReferenceStep step;
      fields >> step.action;
      for (int i = 0; i < state_size; ++i) {
        fields >> token;
        step.state.push_back(ParseDouble(token));
      }
      fields >> token;
      step.reward = ParseDouble(token);
      int terminated = -1;
      fields >> terminated;
      EXPECT_TRUE(terminated == 0 || terminated == 1) << line;
      step.terminated = terminated == 1;
      episode.steps.push_back(step);
    }
    EXPECT_EQ(episode.steps.size(), static_cast<size_t>(n_steps));
    episodes.push_back(std::move(episode));
  }
  return episodes;
}

uint64_t Bits(double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

// The internal state the reference records: the observation for CartPole
// and MountainCar; Acrobot observes cosines and sines, and its Diagnostics()
// give the state.
std::vector<double> StateOf(const Environment& env) {
  if (env.name() != "acrobot") return env.Observation();
  std::vector<double> state;
  for (const NamedValue& value : env.Diagnostics()) {
    state.push_back(value.value);
  }
  return state;
}

// Replays every episode, stopping at the first difference.
void ExpectParity(const EnvConfig& config,
                  const std::vector<ReferenceEpisode>& episodes, int limit) {
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  ASSERT_TRUE(env.ok()) << env.status();
  for (const ReferenceEpisode& episode : episodes) {
    SCOPED_TRACE(episode.env_id + " episode " + std::to_string(episode.index));
    ASSERT_TRUE((*env)->ResetTo(episode.initial_state).ok());
    for (size_t t = 0; t < episode.steps.size(); ++t) {
      SCOPED_TRACE("step " + std::to_string(t + 1));
      const ReferenceStep& expected = episode.steps[t];
      absl::StatusOr<StepResult> step = (*env)->Step(expected.action);
      ASSERT_TRUE(step.ok()) << step.status();
      const std::vector<double> state = StateOf(**env);
      ASSERT_EQ(state.size(), expected.state.size());
      for (size_t i = 0; i < state.size(); ++i) {
        ASSERT_EQ(Bits(state[i]), Bits(expected.state[i]))
            << "state[" << i << "] " << state[i] << " vs " << expected.state[i];
      }
      ASSERT_EQ(Bits(step->reward), Bits(expected.reward));
      ASSERT_EQ(step->terminated, expected.terminated);
      const bool last = t + 1 == episode.steps.size();
      ASSERT_EQ(step->truncated, static_cast<int>(t) + 1 == limit);
      // The reference stops exactly where the episode ends.
      ASSERT_EQ(last, step->terminated || step->truncated);
    }
  }
}

// The reference holds 100 episodes of `env_id`, each from its own initial
// state; `config` is our equivalent of that gym environment.
void ExpectFileParity(const std::string& file, const std::string& env_id,
                      int state_size, const EnvConfig& config, int limit) {
  const std::vector<ReferenceEpisode> episodes =
      ReadReference(file, state_size);
  ASSERT_EQ(episodes.size(), 100u);
  for (const ReferenceEpisode& episode : episodes) {
    ASSERT_EQ(episode.env_id, env_id);
  }
  ExpectParity(config, episodes, limit);
}

TEST(ClassicParityTest, CartPoleV1MatchesGymBitForBit) {
  ExpectFileParity("gym_cartpole_trajectories.txt", "CartPole-v1", 4,
                   {"cartpole", {{"time_limit", "500"}}}, 500);
}

TEST(ClassicParityTest, MountainCarClassicMatchesGymBitForBit) {
  ExpectFileParity("gym_mountaincar_trajectories.txt", "MountainCar-v0", 2,
                   {"mountaincar", {{"reward", "classic"}}}, 200);
}

// The three conditions of the reference's README hold in this build: glibc's
// pow for gym's x**2, glibc's sin and cos, no FMA contraction.
TEST(ClassicParityTest, AcrobotV1MatchesGymBitForBit) {
  ExpectFileParity("gym_acrobot_trajectories.txt", "Acrobot-v1", 4,
                   {"acrobot", {}}, 500);
}

}  // namespace
}  // namespace ponder
