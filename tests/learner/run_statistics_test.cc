#include "learner/run_statistics.h"

#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(RunStatisticsTest, FinalPerformanceTakesTheLastFifteenPercent) {
  RunStatistics stats;
  stats.AddEpisode(10.0, 1.0);
  stats.AddEpisode(84.9, 2.0);
  stats.AddEpisode(85.0, 10.0);
  stats.AddEpisode(99.0, 20.0);
  const auto [final_performance, episodes] = stats.FinalPerformance(100.0);
  ASSERT_TRUE(final_performance.has_value());
  EXPECT_DOUBLE_EQ(*final_performance, 15.0);
  EXPECT_EQ(episodes, 2);
  EXPECT_FALSE(RunStatistics().FinalPerformance(100.0).first.has_value());
}

TEST(RunStatisticsTest, RecentMeanKeepsTheNewestEpisodes) {
  RunStatistics stats;
  EXPECT_FALSE(stats.RecentMeanReturn().has_value());
  for (size_t i = 0; i < RunStatistics::kRecentEpisodes; ++i) {
    stats.AddEpisode(1.0, 0.0);
  }
  stats.AddEpisode(2.0, 40.0);  // pushes out one 0
  EXPECT_DOUBLE_EQ(*stats.RecentMeanReturn(),
                   40.0 / RunStatistics::kRecentEpisodes);
  EXPECT_EQ(stats.episodes(), RunStatistics::kRecentEpisodes + 1);
}

TEST(RunStatisticsTest, BatchesCountSamplesTracesAndDrops) {
  proto::SampleBatch batch;
  for (int traces : {3, 5}) batch.add_samples()->set_traces(traces);
  RunStatistics stats;
  stats.AddBatch(batch, /*dropped=*/2);
  stats.AddBadMessage();
  EXPECT_EQ(stats.samples_received(), 2);
  EXPECT_EQ(stats.real_steps(), 2);
  EXPECT_EQ(stats.traces(), 8);
  EXPECT_EQ(stats.samples_dropped(), 2);
  EXPECT_EQ(stats.bad_messages(), 1);
}

TEST(RunStatisticsTest, TracesPerStepByEpisodeStepSurviveAResume) {
  proto::SampleBatch longer, shorter;
  for (int traces : {30, 10, 8}) longer.add_samples()->set_traces(traces);
  for (int traces : {20, 12}) shorter.add_samples()->set_traces(traces);
  RunStatistics stats;
  EXPECT_EQ(stats.MeanTracesPerStep(), 0.0);
  EXPECT_TRUE(stats.MeanTracesByEpisodeStep().empty());
  stats.AddBatch(longer, 0);
  stats.AddBatch(shorter, 0);
  EXPECT_DOUBLE_EQ(stats.MeanTracesPerStep(), 80.0 / 5);
  EXPECT_EQ(stats.MeanTracesByEpisodeStep(),
            (std::vector<double>{25.0, 11.0, 8.0}));
  const RunStatistics resumed = RunStatistics::FromState(stats.State());
  EXPECT_EQ(resumed.MeanTracesByEpisodeStep(), stats.MeanTracesByEpisodeStep());
  EXPECT_EQ(resumed.MeanTracesPerStep(), stats.MeanTracesPerStep());
}

}  // namespace
}  // namespace ponder
