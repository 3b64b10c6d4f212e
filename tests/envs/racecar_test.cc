// The racecar against PyBullet's original (the eight reference sequences in
// ../shared/reference/racecar_pybullet_trajectories.json, within the issue's
// tolerances), its episode rules, its exact restore when the car pushes the
// ball, and its racecar-specific bad input.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/racecar_reference.h"
#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

// The bound on each sequence's mean error over the episode.
constexpr double kTolerance = 0.15;

std::unique_ptr<Environment> Make(const EnvConfig& config) {
  absl::StatusOr<std::unique_ptr<Environment>> env = MakeEnvironment(config);
  EXPECT_TRUE(env.ok()) << config.Canonical() << ": " << env.status();
  return env.ok() ? std::move(*env) : nullptr;
}

std::map<std::string, double> DiagnosticsOf(const Environment& env) {
  std::map<std::string, double> named;
  for (const NamedValue& value : env.Diagnostics()) {
    named[value.name] = value.value;
  }
  return named;
}

TEST(RaceCarReferenceTest, EverySequenceStaysWithinTolerance) {
  absl::StatusOr<std::vector<RaceCarSequence>> sequences =
      ReadRaceCarReference(std::string(PONDER_SHARED_DIR) +
                           "/reference/racecar_pybullet_trajectories.json");
  ASSERT_TRUE(sequences.ok())
      << "the reference file is required: " << sequences.status();
  ASSERT_EQ(sequences->size(), 8u);
  std::unique_ptr<Environment> env =
      Make({"racecar", {{"episode", "upstream"}}});
  ASSERT_NE(env, nullptr);
  std::printf("%-16s %10s %12s %10s\n", "sequence", "position_m", "heading_rad",
              "reward");
  for (const RaceCarSequence& sequence : *sequences) {
    SCOPED_TRACE(sequence.name);
    EXPECT_EQ(sequence.steps.size(), 21u);
    absl::StatusOr<RaceCarErrors> errors =
        CompareWithReference(sequence, env.get());
    ASSERT_TRUE(errors.ok()) << errors.status();
    std::printf("%-16s %10.4f %12.4f %10.4f\n", sequence.name.c_str(),
                errors->position, errors->heading, errors->reward);
    EXPECT_LE(errors->position, kTolerance);
    EXPECT_LE(errors->heading, kTolerance);
    EXPECT_LE(errors->reward, kTolerance);
  }
}

int EpisodeLength(Environment* env) {
  env->Reset(4);
  int steps = 0;
  while (true) {
    absl::StatusOr<StepResult> step = env->Step(7);
    EXPECT_TRUE(step.ok()) << step.status();
    if (!step.ok()) return -1;
    ++steps;
    EXPECT_FALSE(step->terminated);
    if (step->truncated) return steps;
  }
}

TEST(RaceCarTest, EpisodeRulesGiveTheirLengths) {
  std::unique_ptr<Environment> paper = Make({"racecar", {}});
  std::unique_ptr<Environment> upstream =
      Make({"racecar", {{"episode", "upstream"}}});
  std::unique_ptr<Environment> short_paper =
      Make({"racecar", {{"time_limit", "3"}}});
  ASSERT_TRUE(paper && upstream && short_paper);
  EXPECT_EQ(EpisodeLength(paper.get()), 20);
  EXPECT_EQ(paper->time_limit(), 20);
  EXPECT_EQ(EpisodeLength(upstream.get()), 21);
  EXPECT_EQ(upstream->time_limit(), 21);
  EXPECT_EQ(EpisodeLength(short_paper.get()), 3);
}

TEST(RaceCarTest, UpstreamLastStepIsTwoPhysicsSteps) {
  // After 20 full steps at top speed the car covers about 0.02 m in the last
  // two physics steps, not the 0.47 m of a full step.
  std::unique_ptr<Environment> env =
      Make({"racecar", {{"episode", "upstream"}}});
  ASSERT_NE(env, nullptr);
  env->Reset(4);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(env->Step(7).ok());
  const double before = DiagnosticsOf(*env)["x"];
  ASSERT_TRUE(env->Step(7).ok());
  const double moved = DiagnosticsOf(*env)["x"] - before;
  EXPECT_GT(moved, 0.01);
  EXPECT_LT(moved, 0.03);
}

TEST(RaceCarTest, ResetPlacesTheBallAsTheOriginal) {
  std::unique_ptr<Environment> env = Make({"racecar", {}});
  ASSERT_NE(env, nullptr);
  for (uint64_t seed = 0; seed < 20; ++seed) {
    env->Reset(seed);
    std::map<std::string, double> named = DiagnosticsOf(*env);
    const double distance = std::hypot(named["ball_x"], named["ball_y"]);
    EXPECT_GE(distance, 5.0 - 1e-6) << seed;
    EXPECT_LT(distance, 7.0 + 1e-6) << seed;
    // The observation is the ball seen from the car, float32-rounded.
    const std::vector<double> obs = env->Observation();
    for (double value : obs) {
      EXPECT_EQ(value, static_cast<double>(static_cast<float>(value)));
    }
    EXPECT_NEAR(std::hypot(obs[0] + named["x"], obs[1] + named["y"]), distance,
                0.01);
  }
}

TEST(RaceCarTest, ResetToSettlesTheBallWhereItWasPut) {
  std::unique_ptr<Environment> env = Make({"racecar", {}});
  ASSERT_NE(env, nullptr);
  ASSERT_TRUE(env->ResetTo({-3.0, 4.0}).ok());
  std::map<std::string, double> named = DiagnosticsOf(*env);
  EXPECT_NEAR(named["ball_x"], -3.0, 1e-6);
  EXPECT_NEAR(named["ball_y"], 4.0, 1e-6);
  EXPECT_NEAR(named["x"], 0.2, 0.01);  // the base is 0.2 m ahead of the origin
  EXPECT_NEAR(named["yaw"], 0.0, 0.01);
}

TEST(RaceCarTest, DrivingIntoTheBallPushesIt) {
  std::unique_ptr<Environment> env = Make({"racecar", {}});
  ASSERT_NE(env, nullptr);
  ASSERT_TRUE(env->ResetTo({1.2, 0.0}).ok());
  double best_reward = -1e9;
  for (int i = 0; i < 6; ++i) {
    absl::StatusOr<StepResult> step = env->Step(7);
    ASSERT_TRUE(step.ok());
    best_reward = std::max(best_reward, step->reward);
  }
  EXPECT_GT(DiagnosticsOf(*env)["ball_x"], 1.5);
  EXPECT_GT(best_reward, -0.05);  // touching
}

// Snapshot, step on, restore, replay: bit-identical, including the upstream
// rule's short last step and steps where the car shoves the ball.
TEST(RaceCarTest, RestoreIsExactWhilePushingTheBall) {
  std::unique_ptr<Environment> real =
      Make({"racecar", {{"episode", "upstream"}}});
  std::unique_ptr<Environment> model =
      Make({"racecar", {{"episode", "upstream"}}});
  ASSERT_TRUE(real && model);
  std::mt19937_64 rng(11);
  struct Record {
    Snapshot before;
    int action = 0;
    std::vector<double> obs;
    double reward = 0.0;
    bool truncated = false;
  };
  std::vector<Record> records;
  for (double ball_y : {0.0, 0.3}) {
    ASSERT_TRUE(real->ResetTo({1.0, ball_y}).ok());
    bool done = false;
    while (!done) {
      Record record;
      record.before = real->Save();
      record.action = rng() % 3 == 0 ? static_cast<int>(rng() % 9) : 7;
      absl::StatusOr<StepResult> step = real->Step(record.action);
      ASSERT_TRUE(step.ok());
      record.obs = real->Observation();
      record.reward = step->reward;
      record.truncated = done = step->truncated;
      records.push_back(std::move(record));
    }
  }
  auto same = [](double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
  };
  for (int cycle = 0; cycle < 500; ++cycle) {
    SCOPED_TRACE("cycle " + std::to_string(cycle));
    (void)model->Step(static_cast<int>(rng() % 9));  // wander off first
    size_t at = rng() % records.size();
    ASSERT_TRUE(model->Restore(records[at].before).ok());
    for (int i = 0; i < 4 && at < records.size(); ++i, ++at) {
      absl::StatusOr<StepResult> step = model->Step(records[at].action);
      ASSERT_TRUE(step.ok()) << step.status();
      const std::vector<double> obs = model->Observation();
      ASSERT_TRUE(same(obs[0], records[at].obs[0]) &&
                  same(obs[1], records[at].obs[1]));
      ASSERT_TRUE(same(step->reward, records[at].reward));
      ASSERT_EQ(step->truncated, records[at].truncated);
      if (step->truncated) break;
    }
  }
}

TEST(RaceCarTest, ReusedEnvironmentMatchesAFreshOne) {
  std::unique_ptr<Environment> fresh = Make({"racecar", {}});
  std::unique_ptr<Environment> reused = Make({"racecar", {}});
  ASSERT_TRUE(fresh && reused);
  ASSERT_TRUE(reused->ResetTo({0.9, 0.1}).ok());
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(reused->Step(8).ok());
  fresh->Reset(21);
  reused->Reset(21);
  EXPECT_EQ(fresh->Save().values(), reused->Save().values());
  for (int action : {7, 8, 8, 2, 4, 6, 1, 7}) {
    absl::StatusOr<StepResult> a = fresh->Step(action);
    absl::StatusOr<StepResult> b = reused->Step(action);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->reward, b->reward);
    EXPECT_EQ(fresh->Observation(), reused->Observation());
  }
}

TEST(RaceCarBadInputTest, BadBallPositionsAreRefused) {
  std::unique_ptr<Environment> env = Make({"racecar", {}});
  ASSERT_NE(env, nullptr);
  env->Reset(2);
  const std::vector<double> before = env->Save().values();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::vector<double>& ball : std::vector<std::vector<double>>{
           {nan, 1.0}, {1.0, inf}, {1e4, 0.0}, {1.0}, {1.0, 2.0, 3.0}}) {
    absl::Status status = env->ResetTo(ball);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(status.message(), HasSubstr("racecar"));
    EXPECT_EQ(env->Save().values(), before);
  }
}

TEST(RaceCarBadInputTest, BadOptionsAreRefusedByName) {
  absl::Status status =
      MakeEnvironment({"racecar", {{"episode", "forever"}}}).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("episode"));
  EXPECT_THAT(status.message(), HasSubstr("upstream"));
  status = MakeEnvironment(
               {"racecar", {{"episode", "upstream"}, {"time_limit", "30"}}})
               .status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("time_limit"));
}

TEST(RaceCarBadInputTest, CorruptSnapshotsAreRefused) {
  std::unique_ptr<Environment> env = Make({"racecar", {}});
  std::unique_ptr<Environment> upstream =
      Make({"racecar", {{"episode", "upstream"}}});
  ASSERT_TRUE(env && upstream);
  env->Reset(2);
  upstream->Reset(2);
  const Snapshot good = env->Save();
  EXPECT_EQ(env->Restore(upstream->Save()).code(),
            absl::StatusCode::kInvalidArgument);
  const size_t n = good.values().size();
  // The step counter, the physics counter, the done flag, and a body value.
  for (const auto& [index, value] : std::vector<std::pair<size_t, double>>{
           {n - 3, -1.0},
           {n - 3, 2.5},
           {n - 2, 1e9},
           {n - 1, 0.5},
           {0, std::numeric_limits<double>::infinity()}}) {
    std::vector<double> values = good.values();
    values[index] = value;
    absl::Status status = env->Restore(Snapshot(good.owner(), values));
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << index;
    EXPECT_THAT(status.message(), HasSubstr("snapshot"));
  }
  EXPECT_EQ(env->Save().values(), good.values());
}

}  // namespace
}  // namespace ponder
