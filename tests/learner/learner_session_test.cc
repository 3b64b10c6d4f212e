// The learner session driven message by message: a peer socket over
// inproc:// plays the actor, a SimulatedClock plays time.
#include "learner/learner_session.h"

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "rundir/run_reader.h"
#include "transport/convert.h"
#include "transport/sample_batch.h"
#include "transport/validation.h"

namespace ponder {
namespace {

class LearnerSessionTest : public testing::Test {
 protected:
  void SetUp() override {
    config_.env = {"cartpole", {}};
    config_.n_mcts = 2;
    config_.budget_seconds = 10.0;
    config_.budget_kind = BudgetKind::kWall;
    config_.actors = 1;
    config_.hidden_units = 8;
    config_.hidden_layers = 1;
    ASSERT_TRUE(config_.Validate().ok());
    absl::StatusOr<WireShape> shape = WireShape::For(config_);
    ASSERT_TRUE(shape.ok());
    parts_.shape = *shape;
    absl::StatusOr<std::unique_ptr<TrainingSchedule>> training =
        TrainingSchedule::Create(config_, parts_.shape.network,
                                 parts_.shape.max_episode_steps);
    ASSERT_TRUE(training.ok());
    training_ = *std::move(training);
    static std::atomic<int> next{0};
    const std::string endpoint =
        absl::StrCat("inproc://learner-session-", next++);
    absl::StatusOr<std::unique_ptr<Socket>> bound =
        Socket::Bind(endpoint, parts_.shape.socket_max_bytes);
    ASSERT_TRUE(bound.ok()) << bound.status();
    learner_socket_ = *std::move(bound);
    absl::StatusOr<std::unique_ptr<Socket>> peer =
        Socket::Connect(endpoint, "peer-a", parts_.shape.socket_max_bytes);
    ASSERT_TRUE(peer.ok());
    peer_ = *std::move(peer);
    dir_ = testing::TempDir() + "/session";
    std::filesystem::remove_all(dir_);
    absl::StatusOr<std::unique_ptr<RunWriter>> writer =
        RunWriter::Create(dir_, Json::object());
    ASSERT_TRUE(writer.ok());
    writer_ = *std::move(writer);
    parts_.clock = &clock_;
    parts_.socket = learner_socket_.get();
    parts_.writer = writer_.get();
    parts_.training = training_.get();
    session_ = std::make_unique<LearnerSession>(config_, options_, parts_,
                                                interrupted_fn_);
    ASSERT_TRUE(session_->Begin().ok());
  }

  // Steps the session until the peer holds a message, and returns it.
  proto::Envelope Next() {
    for (int i = 0; i < 200; ++i) {
      absl::StatusOr<std::optional<RawMessage>> raw = peer_->Receive(0.0);
      EXPECT_TRUE(raw.ok());
      if (raw.ok() && raw->has_value()) {
        absl::StatusOr<proto::Envelope> envelope =
            DecodeEnvelope((*raw)->payload, parts_.shape, Receiver::kActor);
        EXPECT_TRUE(envelope.ok()) << envelope.status();
        return envelope.ok() ? *envelope : proto::Envelope();
      }
      EXPECT_TRUE(session_->Step().ok());
    }
    ADD_FAILURE() << "the learner sent nothing";
    return proto::Envelope();
  }

  void Send(const proto::Envelope& envelope) {
    ASSERT_TRUE(peer_->Send(envelope).ok());
  }

  proto::Envelope Hello(const ExperimentConfig& config) {
    return MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_hello()->set_actor_name("peer-a");
      e->mutable_hello()->set_settings_hash(config.SettingsHash());
      ToProto(config.AgreedSettings(), e->mutable_hello()->mutable_settings());
    });
  }

  proto::Envelope Episode(uint64_t sequence, int steps, bool finished) {
    SampleBatchBuilder builder({.sequence = sequence,
                                .episode = static_cast<int64_t>(sequence - 1),
                                .actor_index = 0,
                                .weights_version = 0});
    for (int i = 0; i < steps; ++i) {
      builder.AddSample({{0.01f * i, 0.0f, 0.02f, 0.0f}, {0.5f, 0.5f}, 1.0f},
                        config_.n_mcts);
    }
    builder.mutable_result()->set_total_return(steps);
    builder.mutable_result()->set_finished(finished);
    builder.mutable_result()->set_terminated(finished);  // before the limit
    OperationCounts counts;
    counts.traces = config_.n_mcts * steps;
    return builder.Finish(counts);
  }

  // Hello, the Welcome and the weights, the acknowledgement and Start.
  void Join() {
    Send(Hello(config_));
    proto::Envelope welcome = Next();
    ASSERT_TRUE(welcome.has_welcome());
    EXPECT_EQ(welcome.welcome().actor_index(), 0);
    EXPECT_EQ(welcome.welcome().schedule(), proto::SCHEDULE_SYNC);
    proto::Envelope weights = Next();
    ASSERT_TRUE(weights.has_weights());
    EXPECT_EQ(weights.weights().version(), 0u);
    EXPECT_EQ(session_->state(), proto::RUN_STATE_WAITING_FOR_ACTORS);
    Send(MakeEnvelope(
        [](proto::Envelope* e) { e->mutable_weights_ack()->set_version(0); }));
    proto::Envelope start = Next();
    ASSERT_TRUE(start.has_start());
    EXPECT_EQ(start.start().budget_kind(), proto::BUDGET_KIND_WALL);
    EXPECT_DOUBLE_EQ(start.start().remaining_seconds(), 10.0);
    EXPECT_EQ(session_->state(), proto::RUN_STATE_RUNNING);
  }

  ExperimentConfig config_;
  LearnerOptions options_;
  SimulatedClock clock_;
  LearnerParts parts_;
  std::unique_ptr<TrainingSchedule> training_;
  std::unique_ptr<Socket> learner_socket_;
  std::unique_ptr<Socket> peer_;
  std::unique_ptr<RunWriter> writer_;
  std::unique_ptr<LearnerSession> session_;
  std::string dir_;
  bool interrupted_ = false;
  // The session holds a reference to this callable.
  std::function<bool()> interrupted_fn_ = [this] { return interrupted_; };
};

TEST_F(LearnerSessionTest, RunsAWholeSyncRunOnTheSimulatedClock) {
  Join();
  clock_.AdvanceWall(2.5);
  Send(Episode(1, 5, /*finished=*/true));
  // Sync: the episode is trained on and the new weights go out (version 0
  // was acknowledged, so at once), then the acknowledgement.
  proto::Envelope weights = Next();
  ASSERT_TRUE(weights.has_weights());
  EXPECT_EQ(weights.weights().version(), 1u);
  proto::Envelope ack = Next();
  ASSERT_TRUE(ack.has_sample_ack());
  EXPECT_EQ(ack.sample_ack().sequence(), 1u);
  EXPECT_EQ(ack.sample_ack().weights_version(), 1u);
  EXPECT_DOUBLE_EQ(ack.sample_ack().remaining_seconds(), 7.5);

  clock_.AdvanceWall(8.0);  // past the budget
  proto::Envelope stop = Next();
  ASSERT_TRUE(stop.has_stop());
  EXPECT_EQ(session_->state(), proto::RUN_STATE_FINISHING);
  Send(MakeEnvelope([](proto::Envelope* e) {
    e->mutable_ledger_report()->set_final(true);
    e->mutable_ledger_report()->mutable_counts()->set_traces(10);
  }));
  for (int i = 0; i < 200 && !session_->done(); ++i) {
    ASSERT_TRUE(session_->Step().ok());
  }
  ASSERT_TRUE(session_->done());
  ASSERT_TRUE(session_->Finish().ok());

  absl::StatusOr<RunSummary> summary = ReadRunSummary(dir_);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_TRUE(summary->finished);
  EXPECT_EQ(summary->episodes, 1);
  EXPECT_EQ(summary->real_steps, 5);
  EXPECT_EQ(summary->traces, 10);
  EXPECT_GT(summary->updates, 0);
  EXPECT_DOUBLE_EQ(summary->overshoot_s, 0.5);
  absl::StatusOr<std::vector<EpisodeRow>> episodes = ReadEpisodes(dir_);
  ASSERT_TRUE(episodes.ok());
  ASSERT_EQ(episodes->size(), 1u);
  EXPECT_EQ((*episodes)[0].time_s, 2.5);
  EXPECT_EQ((*episodes)[0].actor, "actor-0");
  absl::StatusOr<BudgetReport> budget = ReadBudgetReport(dir_);
  ASSERT_TRUE(budget.ok());
  ASSERT_EQ(budget->processes.size(), 2u);
  EXPECT_EQ(budget->processes[1].operations.traces, 10);
  absl::StatusOr<RunProgress> progress = ReadRunProgress(dir_);
  ASSERT_TRUE(progress.ok());
  EXPECT_EQ(progress->state, proto::RUN_STATE_DONE);
}

TEST_F(LearnerSessionTest, RefusesDifferentSettingsNamingTheSetting) {
  ExperimentConfig other = config_;
  other.n_mcts = 3;
  Send(Hello(other));
  proto::Envelope refusal = Next();
  ASSERT_TRUE(refusal.has_refusal());
  EXPECT_EQ(refusal.refusal().setting(), "n_mcts");
  EXPECT_EQ(session_->statistics().bad_messages(), 0);
}

TEST_F(LearnerSessionTest, AnOlderProtocolIsRefusedNamingTheVersion) {
  proto::Envelope hello = Hello(config_);
  hello.set_protocol_version(static_cast<proto::ProtocolVersion>(2));
  Send(hello);
  proto::Envelope refusal = Next();
  ASSERT_TRUE(refusal.has_refusal());
  EXPECT_EQ(refusal.refusal().setting(), "protocol_version");
  EXPECT_NE(refusal.refusal().reason().find("protocol version 2"),
            std::string::npos);
  EXPECT_EQ(session_->statistics().bad_messages(), 1);
}

TEST_F(LearnerSessionTest, DropsMessagesOfPeersThatSaidNoHello) {
  Send(Episode(1, 3, true));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(session_->Step().ok());
  EXPECT_EQ(session_->statistics().bad_messages(), 1);
  EXPECT_EQ(session_->statistics().samples_received(), 0);
}

TEST_F(LearnerSessionTest, AnInterruptedRunEndsUnfinished) {
  Join();
  interrupted_ = true;
  proto::Envelope stop = Next();
  ASSERT_TRUE(stop.has_stop());
  clock_.AdvanceWall(options_.stop_grace_s + 1.0);  // the actor never reports
  for (int i = 0; i < 200 && !session_->done(); ++i) {
    ASSERT_TRUE(session_->Step().ok());
  }
  ASSERT_TRUE(session_->Finish().ok());
  absl::StatusOr<RunSummary> summary = ReadRunSummary(dir_);
  ASSERT_TRUE(summary.ok());
  EXPECT_FALSE(summary->finished);
}

TEST_F(LearnerSessionTest, PingsAreAnsweredWithTheState) {
  Send(MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_ping()->set_nonce(7); }));
  proto::Envelope pong = Next();
  ASSERT_TRUE(pong.has_pong());
  EXPECT_EQ(pong.pong().nonce(), 7u);
  EXPECT_EQ(pong.pong().state(), proto::RUN_STATE_WAITING_FOR_ACTORS);
  EXPECT_EQ(pong.pong().actors_expected(), 1);
}

}  // namespace
}  // namespace ponder
