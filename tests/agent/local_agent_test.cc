// The single-process agent learns CartPole with n_mcts = 8.
#include "agent/local_agent.h"

#include <cstdio>
#include <vector>

#include "gtest/gtest.h"

namespace ponder {
namespace {

double MeanReturn(const std::vector<LocalEpisodeSummary>& episodes,
                  size_t begin, size_t end) {
  double sum = 0.0;
  for (size_t i = begin; i < end; ++i) sum += episodes[i].total_return;
  return sum / static_cast<double>(end - begin);
}

constexpr int kEpisodes = 60;

TEST(LocalAgent, LearnsCartPole) {
  LocalAgentOptions options;
  options.env = {"cartpole", {}};
  options.n_mcts = 8;
  options.episodes = kEpisodes;
  options.seed = 1;
  absl::StatusOr<std::vector<LocalEpisodeSummary>> episodes =
      RunLocalAgent(options);
  ASSERT_TRUE(episodes.ok()) << episodes.status();
  ASSERT_EQ(episodes->size(), static_cast<size_t>(kEpisodes));
  const double first = MeanReturn(*episodes, 0, 10);
  const double last = MeanReturn(*episodes, kEpisodes - 20, kEpisodes);
  std::printf(
      "cartpole n_mcts=8: mean return of episodes 1-10 %.1f, of %d-%d %.1f\n",
      first, kEpisodes - 19, kEpisodes, last);
  EXPECT_GT(last, first + 30.0);
  EXPECT_GT(last, 2 * 22.0);  // a uniform random policy gets about 22
}

TEST(LocalAgent, RefusesBadOptions) {
  LocalAgentOptions options;
  options.env = {"cartpole", {}};
  options.n_mcts = 0;
  EXPECT_EQ(RunLocalAgent(options).status().code(),
            absl::StatusCode::kInvalidArgument);
  options.n_mcts = 8;
  options.env = {"nope", {}};
  EXPECT_FALSE(RunLocalAgent(options).ok());
}

TEST(LocalAgent, SameSeedSameReturns) {
  LocalAgentOptions options;
  options.env = {"cartpole", {}};
  options.episodes = 3;
  options.network.hidden_units = 32;
  absl::StatusOr<std::vector<LocalEpisodeSummary>> a = RunLocalAgent(options);
  absl::StatusOr<std::vector<LocalEpisodeSummary>> b = RunLocalAgent(options);
  ASSERT_TRUE(a.ok() && b.ok());
  for (int e = 0; e < 3; ++e) {
    EXPECT_EQ((*a)[e].total_return, (*b)[e].total_return);
  }
}

}  // namespace
}  // namespace ponder
