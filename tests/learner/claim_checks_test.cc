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

// The forged episode: 200 samples of 8 traces whose search counts
// sat at the old bound (traces x (traces + time limit) evaluations, 2.9
// million, 9,171 modeled seconds at paper2019's prices).
TEST_F(ClaimChecksTest, TheOldBoundsForgedEpisodeIsRefused) {
  proto::SampleBatch batch = Honest(slot_, 200, 8);
  const int64_t traces = 200 * 8;
  OperationCounts counts = FromProto(batch.counts());
  counts.evaluations += traces * (traces + kSteps) + 200;
  counts.path_steps += traces * (traces + kSteps) + 200;
  ToProto(counts, batch.mutable_counts());
  EXPECT_FALSE(CheckBatchClaims(slot_, batch, config_, kSteps).ok());
}

// What a search of 200 steps of 8 traces can do at most: the j-th trace at
// step t walks j - t actions, sum_j j - sum_t 8 t = 1600 x 1601 / 2 -
// 8 x 200 x 199 / 2 = 1,121,600; each trace expands at most one node (one
// model step and one evaluation) and the episode's root is evaluated once.
TEST_F(ClaimChecksTest, AnEpisodeMayClaimWhatASearchOfItsSizeCanDoAndNoMore) {
  const proto::SampleBatch honest = Honest(slot_, 200, 8);
  OperationCounts most = FromProto(honest.counts());
  most.path_steps += 1121600;
  most.model_steps += 1600;
  most.evaluations += 1601;
  proto::SampleBatch batch = honest;
  ToProto(most, batch.mutable_counts());
  EXPECT_TRUE(CheckBatchClaims(slot_, batch, config_, kSteps).ok());
  for (int64_t OperationCounts::*field :
       {&OperationCounts::path_steps, &OperationCounts::model_steps,
        &OperationCounts::evaluations}) {
    OperationCounts more = most;
    more.*field += 1;
    ToProto(more, batch.mutable_counts());
    EXPECT_FALSE(CheckBatchClaims(slot_, batch, config_, kSteps).ok());
  }
}

// One trace a step never walks further than the step's new node.
TEST_F(ClaimChecksTest, OneTraceAStepWalksOneActionAStep) {
  config_.n_mcts = 1;
  proto::SampleBatch batch = Honest(slot_, 50, 1);
  OperationCounts counts = FromProto(batch.counts());
  counts.path_steps += 50;
  ToProto(counts, batch.mutable_counts());
  EXPECT_TRUE(CheckBatchClaims(slot_, batch, config_, kSteps).ok());
  counts.path_steps += 1;
  ToProto(counts, batch.mutable_counts());
  EXPECT_FALSE(CheckBatchClaims(slot_, batch, config_, kSteps).ok());
}

// The fixed rule runs n_mcts traces a step, never more.
TEST_F(ClaimChecksTest, AStepHasAtMostTheRulesTraces) {
  EXPECT_EQ(MaxTracesPerStep(config_), 8);
  EXPECT_FALSE(
      CheckBatchClaims(slot_, Honest(slot_, 5, 9), config_, kSteps).ok());
}

// A cut step's traces left no sample; they walk from the last root.
TEST_F(ClaimChecksTest, ACutStepsTracesWalkFromTheLastRoot) {
  proto::SampleBatch batch = Honest(slot_, 2, 8);
  OperationCounts counts = FromProto(batch.counts());
  counts.traces += 3;
  // Steps 0 and 1: 36 + (8 x 8 - 8 + 36) = 128; the cut step (t = 2) the
  // traces 17 to 19, less 2 each: 15 + 16 + 17 = 48.
  counts.path_steps += 128 + 48;
  ToProto(counts, batch.mutable_counts());
  EXPECT_TRUE(CheckBatchClaims(slot_, batch, config_, kSteps).ok());
  counts.path_steps += 1;
  ToProto(counts, batch.mutable_counts());
  EXPECT_FALSE(CheckBatchClaims(slot_, batch, config_, kSteps).ok());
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

// A report's episode has no samples: its traces are taken as early as they
// can be, 8 a step: for 20 traces 36 + (9 + ... + 16 - 8 x 1) + (17 + ... +
// 20 - 4 x 2) = 36 + 92 + 66 = 194 path steps.
TEST_F(ClaimChecksTest, AReportsSearchIsBoundedAsItsTracesEarliest) {
  OperationCounts counts = slot_.batch_counts;
  counts.real_steps += 2;
  counts.traces += 20;
  counts.episodes += 1;
  counts.path_steps += 194;
  counts.evaluations += 21;
  EXPECT_TRUE(CheckReportClaims(slot_, counts, config_, kSteps).ok());
  counts.path_steps += 1;
  EXPECT_FALSE(CheckReportClaims(slot_, counts, config_, kSteps).ok());
  counts.path_steps -= 1;
  counts.evaluations += 1;
  EXPECT_FALSE(CheckReportClaims(slot_, counts, config_, kSteps).ok());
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
