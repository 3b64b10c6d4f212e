// Exact snapshot/restore for every registered environment: restoring any
// snapshot into another instance, after unrelated steps, and replaying the same
// actions gives bit-identical observations, rewards and flags.
#include <cstdint>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

// Bullet-based environments step thousands of times slower than the closed
// forms; keep their share of the test time affordable.
int CyclesFor(const std::string& name) {
  return name == "racecar" ? 300 : 5000;
}

struct Record {
  Snapshot before;  // state before `action`
  int action;
  std::vector<double> obs;  // after the step
  StepResult step;
};

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameStep(const Record& expected, const std::vector<double>& obs,
                    const StepResult& step) {
  ASSERT_EQ(obs.size(), expected.obs.size());
  for (size_t i = 0; i < obs.size(); ++i) {
    ASSERT_TRUE(SameBits(obs[i], expected.obs[i]))
        << "obs[" << i << "] " << obs[i] << " vs " << expected.obs[i];
  }
  ASSERT_TRUE(SameBits(step.reward, expected.step.reward))
      << step.reward << " vs " << expected.step.reward;
  ASSERT_EQ(step.terminated, expected.step.terminated);
  ASSERT_EQ(step.truncated, expected.step.truncated);
}

// Plays whole episodes with random actions, recording everything.
std::vector<Record> RecordEpisodes(Environment* env, int min_steps,
                                   std::mt19937_64* rng) {
  std::vector<Record> records;
  uint64_t seed = 100;
  env->Reset(seed);
  while (static_cast<int>(records.size()) < min_steps) {
    Record record;
    record.before = env->Save();
    record.action = static_cast<int>((*rng)() % env->num_actions());
    absl::StatusOr<StepResult> step = env->Step(record.action);
    EXPECT_TRUE(step.ok()) << step.status();
    if (!step.ok()) return records;
    record.step = *step;
    record.obs = env->Observation();
    records.push_back(std::move(record));
    if (step->terminated || step->truncated) env->Reset(++seed);
  }
  return records;
}

class EnvRestoreTest : public testing::TestWithParam<std::string> {};

TEST_P(EnvRestoreTest, RestoreAndReplayIsBitIdentical) {
  const std::string name = GetParam();
  absl::StatusOr<std::unique_ptr<Environment>> real =
      MakeEnvironment({name, {}});
  absl::StatusOr<std::unique_ptr<Environment>> model =
      MakeEnvironment({name, {}});
  ASSERT_TRUE(real.ok()) << real.status();
  ASSERT_TRUE(model.ok()) << model.status();
  std::mt19937_64 rng(7);
  const int cycles = CyclesFor(name);
  const std::vector<Record> records =
      RecordEpisodes(real->get(), std::max(200, cycles / 10), &rng);
  ASSERT_FALSE(HasFailure());
  (*model)->Reset(999);

  for (int cycle = 0; cycle < cycles; ++cycle) {
    SCOPED_TRACE("cycle " + std::to_string(cycle));
    // Wander off first, as a search does between visits to a node.
    const int detour = static_cast<int>(rng() % 4);
    for (int i = 0; i < detour; ++i) {
      const int action = static_cast<int>(rng() % (*model)->num_actions());
      if (!(*model)->Step(action).ok()) break;  // the detour's episode ended
    }
    size_t at = rng() % records.size();
    ASSERT_TRUE((*model)->Restore(records[at].before).ok());
    ASSERT_EQ((*model)->Save().values(), records[at].before.values());
    const int replay = 1 + static_cast<int>(rng() % 8);
    for (int i = 0; i < replay && at < records.size(); ++i, ++at) {
      const Record& expected = records[at];
      absl::StatusOr<StepResult> step = (*model)->Step(expected.action);
      ASSERT_TRUE(step.ok()) << step.status();
      ExpectSameStep(expected, (*model)->Observation(), *step);
      if (step->terminated || step->truncated) {
        EXPECT_EQ((*model)->Step(0).status().code(),
                  absl::StatusCode::kFailedPrecondition);
        break;
      }
    }
  }
}

TEST_P(EnvRestoreTest, SameSeedGivesSameEpisode) {
  const std::string name = GetParam();
  absl::StatusOr<std::unique_ptr<Environment>> a = MakeEnvironment({name, {}});
  absl::StatusOr<std::unique_ptr<Environment>> b = MakeEnvironment({name, {}});
  ASSERT_TRUE(a.ok() && b.ok());
  std::mt19937_64 rng_a(3), rng_b(3);
  const std::vector<Record> first = RecordEpisodes(a->get(), 50, &rng_a);
  const std::vector<Record> second = RecordEpisodes(b->get(), 50, &rng_b);
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    ExpectSameStep(first[i], second[i].obs, second[i].step);
    ASSERT_EQ(first[i].before.values(), second[i].before.values());
  }
}

INSTANTIATE_TEST_SUITE_P(AllEnvironments, EnvRestoreTest,
                         testing::ValuesIn(EnvironmentNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace ponder
