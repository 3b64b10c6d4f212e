// The learner session driven message by message: a peer socket over
// inproc:// plays the actor, a SimulatedClock plays time.
#include "learner/learner_session.h"

#include <atomic>
#include <filesystem>
#include <fstream>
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
    absl::StatusOr<std::unique_ptr<Socket>> bound =
        Socket::Bind(Endpoint(), parts_.shape.socket_max_bytes);
    ASSERT_TRUE(bound.ok()) << bound.status();
    learner_socket_ = *std::move(bound);
    absl::StatusOr<std::unique_ptr<Socket>> peer = Socket::Connect(
        learner_socket_->endpoint(), "peer-a", parts_.shape.socket_max_bytes);
    ASSERT_TRUE(peer.ok());
    peer_ = *std::move(peer);
    dir_ = testing::TempDir() + "/session";
    std::filesystem::remove_all(dir_);
    absl::StatusOr<std::unique_ptr<RunWriter>> writer =
        RunWriter::Create(dir_, RunConfig());
    ASSERT_TRUE(writer.ok());
    writer_ = *std::move(writer);
    parts_.clock = &clock_;
    parts_.socket = learner_socket_.get();
    parts_.writer = writer_.get();
    parts_.training = training_.get();
  }

  // inproc:// by default; a dropped connection is noticed only over TCP.
  virtual std::string Endpoint() {
    static std::atomic<int> next{0};
    return absl::StrCat("inproc://learner-session-", next++);
  }

  // The session, begun on first use so that a test may change config_ and
  // options_ before.
  LearnerSession* session() {
    if (session_ == nullptr) {
      session_ = std::make_unique<LearnerSession>(config_, options_, parts_,
                                                  interrupted_fn_);
      EXPECT_TRUE(session()->Begin().ok());
    }
    return session_.get();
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
      EXPECT_TRUE(session()->Step().ok());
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

  // The next episode of an honest actor: its counts and resume point move
  // on by its samples.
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
    counts_.traces += config_.n_mcts * steps;
    counts_.real_steps += steps;
    counts_.episodes += 1;
    total_steps_ += steps;
    builder.mutable_resume_point()->set_total_real_steps(total_steps_);
    builder.mutable_resume_point()->set_sigma(1.0);
    return builder.Finish(counts_);
  }

  proto::Envelope Ledger(bool final, double wall_s = 0.0, double cpu_s = 0.0) {
    return MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_ledger_report()->set_final(final);
      e->mutable_ledger_report()->mutable_wall()->set_plan(wall_s);
      e->mutable_ledger_report()->mutable_cpu()->set_plan(cpu_s);
      ToProto(counts_, e->mutable_ledger_report()->mutable_counts());
    });
  }

  // Hello, the Welcome and the weights, the acknowledgement and Start.
  void Join() {
    Send(Hello(config_));
    proto::Envelope welcome = Next();
    ASSERT_TRUE(welcome.has_welcome());
    EXPECT_EQ(welcome.welcome().actor_index(), 0);
    EXPECT_EQ(welcome.welcome().run_id(), session()->run_id());
    EXPECT_EQ(welcome.run_id(), session()->run_id());
    peer_->StampRunId(welcome.welcome().run_id());
    EXPECT_EQ(welcome.welcome().schedule(), proto::SCHEDULE_SYNC);
    proto::Envelope weights = Next();
    ASSERT_TRUE(weights.has_weights());
    EXPECT_EQ(weights.weights().version(), 0u);
    EXPECT_EQ(session()->state(), proto::RUN_STATE_WAITING_FOR_ACTORS);
    Send(MakeEnvelope(
        [](proto::Envelope* e) { e->mutable_weights_ack()->set_version(0); }));
    proto::Envelope start = Next();
    ASSERT_TRUE(start.has_start());
    EXPECT_EQ(start.start().budget_kind(), ToProto(config_.budget_kind));
    EXPECT_DOUBLE_EQ(start.start().remaining_seconds(), config_.budget_seconds);
    EXPECT_EQ(session()->state(), proto::RUN_STATE_RUNNING);
  }

  ExperimentConfig config_;
  OperationCounts counts_;  // the peer's, as an honest actor counts
  int64_t total_steps_ = 0;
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
  EXPECT_EQ(session()->state(), proto::RUN_STATE_FINISHING);
  Send(Ledger(/*final=*/true));
  for (int i = 0; i < 200 && !session()->done(); ++i) {
    ASSERT_TRUE(session()->Step().ok());
  }
  ASSERT_TRUE(session()->done());
  ASSERT_TRUE(session()->Finish().ok());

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

TEST_F(LearnerSessionTest, WhereTheTimeWentIsWrittenWhileTheRunGoesOn) {
  Join();
  clock_.AdvanceWall(2.0);
  Send(Ledger(/*final=*/false, /*wall_s=*/1.5));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(session()->Step().ok());
  clock_.AdvanceWall(options_.progress_every_s);
  ASSERT_TRUE(session()->Step().ok());
  ASSERT_EQ(session()->state(), proto::RUN_STATE_RUNNING);
  absl::StatusOr<BudgetReport> so_far = ReadBudgetSoFar(dir_);
  ASSERT_TRUE(so_far.ok()) << so_far.status();
  ASSERT_EQ(so_far->processes.size(), 2u);
  EXPECT_EQ(so_far->processes[0].name, "learner");
  EXPECT_EQ(so_far->processes[1].name, "actor-0");
  EXPECT_DOUBLE_EQ(so_far->processes[1].wall[TimeCategory::kPlan], 1.5);
  EXPECT_GT(so_far->elapsed_s, 0.0);
  EXPECT_TRUE(absl::IsNotFound(ReadBudgetReport(dir_).status()));
}

TEST_F(LearnerSessionTest, RefusesDifferentSettingsNamingTheSetting) {
  parts_.peers_authenticated = true;
  ExperimentConfig other = config_;
  other.n_mcts = 3;
  Send(Hello(other));
  proto::Envelope refusal = Next();
  ASSERT_TRUE(refusal.has_refusal());
  EXPECT_EQ(refusal.refusal().setting(), "n_mcts");
  EXPECT_EQ(session()->statistics().bad_messages(), 0);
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
  EXPECT_EQ(session()->statistics().bad_messages(), 1);
}

TEST_F(LearnerSessionTest, DropsMessagesOfPeersThatSaidNoHello) {
  Send(Episode(1, 3, true));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(session()->Step().ok());
  EXPECT_EQ(session()->statistics().bad_messages(), 1);
  EXPECT_EQ(session()->statistics().samples_received(), 0);
}

TEST_F(LearnerSessionTest, AnInterruptedRunEndsUnfinished) {
  Join();
  interrupted_ = true;
  proto::Envelope stop = Next();
  ASSERT_TRUE(stop.has_stop());
  clock_.AdvanceWall(options_.stop_grace_s + 1.0);  // the actor never reports
  for (int i = 0; i < 200 && !session()->done(); ++i) {
    ASSERT_TRUE(session()->Step().ok());
  }
  ASSERT_TRUE(session()->Finish().ok());
  absl::StatusOr<RunSummary> summary = ReadRunSummary(dir_);
  ASSERT_TRUE(summary.ok());
  EXPECT_FALSE(summary->finished);
}

TEST_F(LearnerSessionTest, StrangersLearnOnlyThatTheLearnerIsAlive) {
  Send(MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_ping()->set_nonce(7); }));
  proto::Envelope pong = Next();
  ASSERT_TRUE(pong.has_pong());
  EXPECT_EQ(pong.pong().nonce(), 7u);
  EXPECT_EQ(pong.pong().state(), proto::RUN_STATE_UNSPECIFIED);
  EXPECT_EQ(pong.pong().actors_expected(), 0);
  EXPECT_EQ(pong.pong().weights_version(), 0u);
}

TEST_F(LearnerSessionTest, AdmittedActorsAndAuthenticatedPeersLearnTheState) {
  Join();
  Send(MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_ping()->set_nonce(7); }));
  proto::Envelope pong = Next();
  ASSERT_TRUE(pong.has_pong());
  EXPECT_EQ(pong.pong().state(), proto::RUN_STATE_RUNNING);
  EXPECT_EQ(pong.pong().actors_expected(), 1);
}

// The issue: the refusal named the first differing setting to anyone, an
// oracle of the run's settings in 22 Hellos.
TEST_F(LearnerSessionTest, AStrangersRefusalNamesNoSetting) {
  ExperimentConfig other = config_;
  other.n_mcts = 37;
  Send(Hello(other));
  proto::Envelope refusal = Next();
  ASSERT_TRUE(refusal.has_refusal());
  EXPECT_EQ(refusal.refusal().setting(), "");
  EXPECT_EQ(refusal.refusal().reason().find("n_mcts"), std::string::npos)
      << refusal.refusal().reason();
  EXPECT_EQ(refusal.refusal().reason().find("37"), std::string::npos)
      << refusal.refusal().reason();
}

TEST_F(LearnerSessionTest, ARefusalNamesTheSettingButNotTheLearnersValue) {
  parts_.peers_authenticated = true;
  ExperimentConfig other = config_;
  other.n_mcts = 37;
  Send(Hello(other));
  proto::Envelope refusal = Next();
  ASSERT_TRUE(refusal.has_refusal());
  EXPECT_EQ(refusal.refusal().setting(), "n_mcts");
  EXPECT_NE(refusal.refusal().reason().find("'37'"), std::string::npos);
  EXPECT_EQ(refusal.refusal().reason().find(absl::StrCat(config_.n_mcts)),
            std::string::npos)
      << refusal.refusal().reason();
}

TEST_F(LearnerSessionTest, ARepeatedHelloGetsTheWelcomeButNoMoreWeights) {
  Join();
  for (int i = 0; i < 5; ++i) Send(Hello(config_));
  int welcomes = 0;
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(session()->Step().ok());
    absl::StatusOr<std::optional<RawMessage>> raw = peer_->Receive(0.0);
    ASSERT_TRUE(raw.ok());
    if (!raw->has_value()) continue;
    absl::StatusOr<proto::Envelope> envelope =
        DecodeEnvelope((*raw)->payload, parts_.shape, Receiver::kActor);
    ASSERT_TRUE(envelope.ok());
    EXPECT_TRUE(envelope->has_welcome()) << envelope->DebugString();
    welcomes += envelope->has_welcome() ? 1 : 0;
  }
  EXPECT_EQ(welcomes, 5);
}

TEST_F(LearnerSessionTest, MessagesOfAnotherRunAreDropped) {
  Join();
  peer_->StampRunId(session()->run_id() + 1);
  Send(Episode(1, 5, /*finished=*/true));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(session()->Step().ok());
  EXPECT_EQ(session()->statistics().bad_messages(), 1);
  EXPECT_EQ(session()->statistics().samples_received(), 0);
}

TEST_F(LearnerSessionTest, ClaimsThatCannotBeTrueAreDropped) {
  Join();
  clock_.AdvanceWall(1.0);
  // More seconds than have passed since the learner began.
  Send(Ledger(/*final=*/false, /*wall_s=*/1e6));
  // Counts that disagree with the samples: 5 samples, 50 real steps.
  proto::Envelope lying = Episode(1, 5, /*finished=*/true);
  lying.mutable_sample_batch()->mutable_counts()->set_real_steps(50);
  Send(lying);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(session()->Step().ok());
  EXPECT_EQ(session()->statistics().bad_messages(), 2);
  EXPECT_EQ(session()->statistics().samples_received(), 0);
}

// The issue: a CPU budget let one report claim the learner's cores x the
// wall time passed (a 40 CPU-second run ended after 7.5 s on 2 cores, and
// on 64 cores one report would end it). An actor plays on one core.
TEST_F(LearnerSessionTest, ACpuClaimIsBoundedByOneCoreOfTheActor) {
  config_.budget_kind = BudgetKind::kCpu;
  config_.budget_seconds = 40.0;
  Join();
  clock_.AdvanceWall(10.0);
  // Two cores' worth of the 10 s passed (and the 2 s of slack).
  Send(Ledger(/*final=*/false, /*wall_s=*/10.0, /*cpu_s=*/23.0));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(session()->Step().ok());
  EXPECT_EQ(session()->statistics().bad_messages(), 1);
  EXPECT_EQ(session()->state(), proto::RUN_STATE_RUNNING);
  // One busy core's worth is charged.
  Send(Ledger(/*final=*/false, /*wall_s=*/10.0, /*cpu_s=*/10.0));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(session()->Step().ok());
  EXPECT_EQ(session()->statistics().bad_messages(), 1);
  Send(MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_ping()->set_nonce(7); }));
  proto::Envelope pong = Next();
  ASSERT_TRUE(pong.has_pong());
  EXPECT_EQ(pong.pong().state(), proto::RUN_STATE_RUNNING);
  // The simulated learner spent no CPU time of its own.
  EXPECT_DOUBLE_EQ(pong.pong().time_s(), 10.0);
}

TEST_F(LearnerSessionTest, ARunHasNoMoreActorsThanItsSlots) {
  Join();
  absl::StatusOr<std::unique_ptr<Socket>> stranger = Socket::Connect(
      learner_socket_->endpoint(), "peer-b", parts_.shape.socket_max_bytes);
  ASSERT_TRUE(stranger.ok());
  ASSERT_TRUE((*stranger)->Send(Hello(config_)).ok());
  std::optional<proto::Envelope> answer;
  for (int i = 0; i < 200 && !answer.has_value(); ++i) {
    ASSERT_TRUE(session()->Step().ok());
    absl::StatusOr<std::optional<RawMessage>> raw = (*stranger)->Receive(0.0);
    ASSERT_TRUE(raw.ok());
    if (raw->has_value()) {
      answer = *DecodeEnvelope((*raw)->payload, parts_.shape, Receiver::kActor);
    }
  }
  ASSERT_TRUE(answer.has_value());
  ASSERT_TRUE(answer->has_refusal());
  // It may try again later; a stranger is not told how many slots there are.
  EXPECT_EQ(answer->refusal().setting(), "actor_slots");
  EXPECT_EQ(answer->refusal().reason(), "every actor slot is held");
}

TEST_F(LearnerSessionTest, ASilentActorsSlotGoesToAReplacementThatContinues) {
  config_.budget_seconds = 100.0;
  Join();
  Send(Episode(1, 5, /*finished=*/true));
  ASSERT_TRUE(Next().has_weights());
  ASSERT_TRUE(Next().has_sample_ack());
  clock_.AdvanceWall(options_.actor_timeout_s + 1.0);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(session()->Step().ok());
  absl::StatusOr<std::unique_ptr<Socket>> replacement = Socket::Connect(
      learner_socket_->endpoint(), "peer-b", parts_.shape.socket_max_bytes);
  ASSERT_TRUE(replacement.ok());
  ASSERT_TRUE((*replacement)->Send(Hello(config_)).ok());
  std::optional<proto::Envelope> welcome;
  for (int i = 0; i < 200 && !welcome.has_value(); ++i) {
    ASSERT_TRUE(session()->Step().ok());
    absl::StatusOr<std::optional<RawMessage>> raw =
        (*replacement)->Receive(0.0);
    ASSERT_TRUE(raw.ok());
    if (raw->has_value()) {
      welcome =
          *DecodeEnvelope((*raw)->payload, parts_.shape, Receiver::kActor);
    }
  }
  ASSERT_TRUE(welcome.has_value());
  ASSERT_TRUE(welcome->has_welcome()) << welcome->DebugString();
  EXPECT_EQ(welcome->welcome().actor_index(), 0);
  ASSERT_TRUE(welcome->welcome().has_resume());
  EXPECT_EQ(welcome->welcome().resume().next_episode(), 1);
  EXPECT_EQ(welcome->welcome().resume().total_real_steps(), 5);
  EXPECT_EQ(welcome->welcome().resume().counts().real_steps(), 5);

  // The departed process's messages no longer count: it is told to stop.
  Send(Episode(2, 5, /*finished=*/true));
  proto::Envelope told = Next();
  ASSERT_TRUE(told.has_refusal()) << told.DebugString();
  EXPECT_NE(told.refusal().reason().find("replacement"), std::string::npos);
  EXPECT_EQ(session()->statistics().samples_received(), 5);

  interrupted_ = true;
  clock_.AdvanceWall(options_.stop_grace_s + 1.0);
  for (int i = 0; i < 200 && !session()->done(); ++i) {
    ASSERT_TRUE(session()->Step().ok());
  }
  ASSERT_TRUE(session()->Finish().ok());
  absl::StatusOr<RunSummary> summary = ReadRunSummary(dir_);
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(summary->departures, 1);
  absl::StatusOr<BudgetReport> budget = ReadBudgetReport(dir_);
  ASSERT_TRUE(budget.ok());
  ASSERT_EQ(budget->processes.size(), 2u);
  EXPECT_EQ(budget->processes[1].processes, 2);
}

TEST_F(LearnerSessionTest, AFailedCheckpointIsRetriedAndTheRunGoesOn) {
  config_.checkpoint_every_seconds = 1.0;
  Join();
  // A file where the checkpoints folder was: every checkpoint write fails.
  std::filesystem::remove_all(dir_ + "/checkpoints");
  { std::ofstream blocker(dir_ + "/checkpoints"); }
  for (int episode = 1; episode <= 3; ++episode) {
    clock_.AdvanceWall(1.5);
    Send(Episode(episode, 5, /*finished=*/true));
    proto::Envelope weights = Next();
    ASSERT_TRUE(weights.has_weights());
    ASSERT_TRUE(Next().has_sample_ack());
    Send(MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_weights_ack()->set_version(weights.weights().version());
    }));
  }
  clock_.AdvanceWall(10.0);
  ASSERT_TRUE(Next().has_stop());
  Send(Ledger(/*final=*/true));
  for (int i = 0; i < 200 && !session()->done(); ++i) {
    ASSERT_TRUE(session()->Step().ok());
  }
  // The final checkpoint lies outside checkpoints/ and is written.
  EXPECT_TRUE(session()->Finish().ok());
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/checkpoint.bin"));
  absl::StatusOr<RunSummary> summary = ReadRunSummary(dir_);
  ASSERT_TRUE(summary.ok());
  EXPECT_TRUE(summary->finished);
  EXPECT_EQ(summary->episodes, 3);
  EXPECT_GE(summary->checkpoint_failures, 3);
}

class LearnerSessionOverTcpTest : public LearnerSessionTest {
 protected:
  std::string Endpoint() override { return "tcp://127.0.0.1:*"; }

  // Joins, spends the budget and takes the Stop.
  void JoinAndFinish() {
    // Silence alone never departs the actor here.
    options_.actor_timeout_s = 1000.0;
    Join();
    clock_.AdvanceWall(config_.budget_seconds + 1.0);
    ASSERT_TRUE(Next().has_stop());
    ASSERT_EQ(session()->state(), proto::RUN_STATE_FINISHING);
  }

  // Steps for about a second of real time, so that the learner notices the
  // dropped connection, then past the stop grace to the end of the run.
  RunSummary StepToTheEnd() {
    for (int i = 0; i < 200 && !session()->done(); ++i) {
      EXPECT_TRUE(session()->Step().ok());
    }
    clock_.AdvanceWall(options_.stop_grace_s + 1.0);
    for (int i = 0; i < 200 && !session()->done(); ++i) {
      EXPECT_TRUE(session()->Step().ok());
    }
    EXPECT_TRUE(session()->done());
    EXPECT_TRUE(session()->Finish().ok());
    absl::StatusOr<RunSummary> summary = ReadRunSummary(dir_);
    EXPECT_TRUE(summary.ok()) << summary.status();
    return summary.ok() ? *summary : RunSummary();
  }
};

TEST_F(LearnerSessionOverTcpTest, AnActorLeavingAfterItsFinalReportStays) {
  JoinAndFinish();
  Send(Ledger(/*final=*/true));
  peer_.reset();  // the drop may be noticed before the report
  const RunSummary summary = StepToTheEnd();
  EXPECT_TRUE(summary.finished);
  EXPECT_EQ(summary.departures, 0);
}

TEST_F(LearnerSessionOverTcpTest, AnActorLeavingWithoutAFinalReportDeparts) {
  JoinAndFinish();
  peer_.reset();
  const RunSummary summary = StepToTheEnd();
  EXPECT_TRUE(summary.finished);
  EXPECT_EQ(summary.departures, 1);
}

}  // namespace
}  // namespace ponder
