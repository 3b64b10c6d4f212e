#include "learner/claim_checks.h"

#include "gtest/gtest.h"
#include "transport/convert.h"
#include "transport/sample_batch.h"

namespace ponder {
namespace {

constexpr int kSteps = 200;  // the time limit

// An honest actor's batch of `steps` steps of `traces` traces each, after
// `slot`'s newest batch.
proto::SampleBatch Honest(const ActorEntry& slot, int steps, int traces) {
  SampleBatchBuilder builder({.sequence = 1});
  for (int i = 0; i < steps; ++i) {
    builder.AddSample({{0.0f, 0.0f, 0.0f, 0.0f}, {0.5f, 0.5f}, 1.0f}, traces);
  }
  OperationCounts counts = slot.batch_counts;
  counts.real_steps += steps;
  counts.traces += static_cast<int64_t>(steps) * traces;
  counts.episodes += 1;
  builder.mutable_resume_point()->set_total_real_steps(
      slot.resume_point.total_real_steps() + steps);
  builder.mutable_resume_point()->set_sigma(1.0);
  return builder.Finish(counts).sample_batch();
}

class ClaimChecksTest : public testing::Test {
 protected:
  void SetUp() override {
    config_.n_mcts = 8;
    slot_.batch_counts.real_steps = 10;
    slot_.batch_counts.traces = 80;
    slot_.batch_counts.episodes = 1;
    slot_.counts = slot_.batch_counts;
    slot_.resume_point.set_total_real_steps(10);
  }
  ExperimentConfig config_;
  ActorEntry slot_;
};

TEST_F(ClaimChecksTest, AnHonestBatchPasses) {
  EXPECT_TRUE(
      CheckBatchClaims(slot_, Honest(slot_, 5, 8), config_, kSteps).ok());
}

TEST_F(ClaimChecksTest, ABatchCutInASearchMayCountOneUnrecordedStep) {
  proto::SampleBatch batch = Honest(slot_, 5, 8);
  batch.mutable_counts()->set_traces(batch.counts().traces() + 3);
  EXPECT_TRUE(CheckBatchClaims(slot_, batch, config_, kSteps).ok());
}

TEST_F(ClaimChecksTest, EachImpossibleClaimIsNamed) {
  struct Case {
    const char* expected;
    void (*lie)(proto::SampleBatch*);
  } cases[] = {
      {"real_steps moved by",
       [](proto::SampleBatch* b) { b->mutable_counts()->set_real_steps(99); }},
      {"counts.traces moved",
       [](proto::SampleBatch* b) { b->mutable_counts()->set_traces(1000000); }},
      {"went back",
       [](proto::SampleBatch* b) { b->mutable_counts()->set_traces(1); }},
      {"more than one",
       [](proto::SampleBatch* b) { b->mutable_counts()->set_episodes(9); }},
      {"claim training",
       [](proto::SampleBatch* b) { b->mutable_counts()->set_updates(5); }},
      {"more than",
       [](proto::SampleBatch* b) {
         b->mutable_samples(0)->set_traces(100000);
       }},
      {"total_real_steps",
       [](proto::SampleBatch* b) {
         b->mutable_resume_point()->set_total_real_steps(3);
       }},
      {"normalisation",
       [](proto::SampleBatch* b) { b->mutable_resume_point()->set_sigma(0); }},
      {"evaluations",
       [](proto::SampleBatch* b) {
         b->mutable_counts()->set_evaluations(int64_t{1} << 40);
       }},
  };
  for (const Case& c : cases) {
    proto::SampleBatch batch = Honest(slot_, 5, 8);
    c.lie(&batch);
    absl::Status status = CheckBatchClaims(slot_, batch, config_, kSteps);
    ASSERT_FALSE(status.ok()) << c.expected;
    EXPECT_NE(status.message().find(c.expected), std::string::npos)
        << status.message();
  }
}

TEST_F(ClaimChecksTest, ABatchMayNotFallBehindTheNewestReport) {
  slot_.counts.traces = 200;  // a report during the next episode
  EXPECT_FALSE(
      CheckBatchClaims(slot_, Honest(slot_, 5, 8), config_, kSteps).ok());
}

TEST_F(ClaimChecksTest, ReportsMayClaimAtMostOneEpisodeMore) {
  OperationCounts counts = slot_.batch_counts;
  counts.real_steps += kSteps;
  counts.traces += kSteps * 8;
  counts.episodes += 1;
  EXPECT_TRUE(CheckReportClaims(slot_, counts, config_, kSteps).ok());
  counts.real_steps += 1;
  EXPECT_FALSE(CheckReportClaims(slot_, counts, config_, kSteps).ok());
  OperationCounts training = slot_.batch_counts;
  training.updates = 1;
  EXPECT_FALSE(CheckReportClaims(slot_, training, config_, kSteps).ok());
}

TEST(CountsGrowTest, NamesTheCountThatWentBack) {
  OperationCounts before;
  before.evaluations = 10;
  OperationCounts after;
  absl::Status status = CheckCountsGrow(before, after, "ledger_report");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("ledger_report: counts.evaluations"),
            std::string::npos);
  EXPECT_TRUE(CheckCountsGrow(after, before, "x").ok());
}

}  // namespace
}  // namespace ponder
