// The actor session driven message by message: the test plays the learner
// on a bound socket, a SimulatedClock plays time, and the session runs on a
// thread of its own as it would in its process.
#include "actor/actor_session.h"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "net/network.h"
#include "transport/convert.h"
#include "transport/validation.h"

namespace ponder {
namespace {

constexpr uint64_t kRunId = 77;
constexpr int kSlot = 2;

class ActorSessionTest : public testing::Test {
 protected:
  void SetUp() override {
    config_.env = {"cartpole", {}};
    config_.n_mcts = 2;
    config_.hidden_units = 8;
    config_.hidden_layers = 1;
    ASSERT_TRUE(config_.Validate().ok());
    absl::StatusOr<WireShape> shape = WireShape::For(config_);
    ASSERT_TRUE(shape.ok());
    parts_.shape = *shape;
    absl::StatusOr<SlotPlayerFactory> players =
        SlotPlayerFactory::Create(config_, &clock_);
    ASSERT_TRUE(players.ok()) << players.status();
    players_.emplace(*std::move(players));
    absl::StatusOr<std::unique_ptr<Socket>> learner =
        Socket::Bind(Endpoint(), parts_.shape.socket_max_bytes);
    ASSERT_TRUE(learner.ok()) << learner.status();
    learner_ = *std::move(learner);
    options_.connect = learner_->endpoint();
    options_.name = "a1";
    absl::StatusOr<std::unique_ptr<Socket>> actor = Socket::Connect(
        options_.connect, "a1/test", parts_.shape.socket_max_bytes);
    ASSERT_TRUE(actor.ok());
    actor_socket_ = *std::move(actor);
    parts_.clock = &clock_;
    parts_.socket = actor_socket_.get();
    parts_.players = &*players_;
    absl::StatusOr<PolicyValueNetwork> network =
        PolicyValueNetwork::Create(parts_.shape.network, 5);
    ASSERT_TRUE(network.ok());
    network_.emplace(*std::move(network));
  }

  // However a test ends, the actor stops (a learner that never answers
  // would keep it waiting on the simulated clock).
  void TearDown() override {
    interrupted_ = true;
    if (actor_.joinable()) actor_.join();
  }

  // inproc:// by default; a dropped connection is noticed only over TCP.
  virtual std::string Endpoint() {
    static std::atomic<int> next{0};
    return absl::StrCat("inproc://actor-session-", next++);
  }

  void StartActor() {
    session_ = std::make_unique<ActorSession>(config_, options_, parts_,
                                              interrupted_fn_);
    actor_ = std::thread([this] {
      status_ = session_->Run();
      ended_ = true;
    });
  }

  // How the session ended; a session still running after 10 s (real time)
  // is a failure, and is interrupted.
  absl::Status ActorEnds() {
    for (int i = 0; i < 1000 && !ended_; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!ended_) {
      ADD_FAILURE() << "the actor is still running";
      interrupted_ = true;
    }
    actor_.join();
    return status_;
  }

  // The next message of the actor, skipping its pings and its ledger
  // reports while it plays (their timing is the actor's business).
  proto::Envelope LearnerReceives() {
    for (int i = 0; i < 200; ++i) {
      absl::StatusOr<std::optional<RawMessage>> raw = learner_->Receive(0.05);
      EXPECT_TRUE(raw.ok()) << raw.status();
      if (!raw.ok() || !raw->has_value()) continue;
      peer_ = (*raw)->peer;
      absl::StatusOr<proto::Envelope> envelope =
          DecodeEnvelope((*raw)->payload, parts_.shape, Receiver::kLearner);
      EXPECT_TRUE(envelope.ok()) << envelope.status();
      if (!envelope.ok()) return proto::Envelope();
      if (envelope->has_ping() || (envelope->has_ledger_report() &&
                                   !envelope->ledger_report().final())) {
        continue;
      }
      return *envelope;
    }
    ADD_FAILURE() << "the actor sent nothing";
    return proto::Envelope();
  }

  // Whether the actor sends anything but chatter for `seconds` (real time).
  bool ActorKeepsQuiet(double seconds) {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      absl::StatusOr<std::optional<RawMessage>> raw = learner_->Receive(0.01);
      if (!raw.ok() || !raw->has_value()) continue;
      absl::StatusOr<proto::Envelope> envelope =
          DecodeEnvelope((*raw)->payload, parts_.shape, Receiver::kLearner);
      if (!envelope.ok()) return false;
      if (!envelope->has_ping() && !envelope->has_ledger_report()) {
        return false;
      }
    }
    return true;
  }

  void LearnerSends(const proto::Envelope& envelope) {
    ASSERT_TRUE(learner_->SendTo(peer_, envelope).ok());
  }

  proto::Envelope Welcome(proto::Schedule schedule) {
    return MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_welcome()->set_actor_index(kSlot);
      e->mutable_welcome()->set_run_id(kRunId);
      e->mutable_welcome()->set_schedule(schedule);
    });
  }

  proto::Envelope Weights(uint64_t version) {
    return MakeEnvelope([&](proto::Envelope* e) {
      *e->mutable_weights() = ToProto(network_->parameters(), version);
    });
  }

  // rates.trace seconds per trace and nothing else, so the modeled charge
  // is the traces run times that.
  proto::Envelope ModeledStart(double remaining_s, BudgetCheck check) {
    rates_.trace = 1.0;
    rates_.check = check;
    return MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_start()->set_budget_kind(proto::BUDGET_KIND_MODELED);
      e->mutable_start()->set_remaining_seconds(remaining_s);
      ToProto(rates_, e->mutable_start()->mutable_rates());
    });
  }

  proto::Envelope Ack(uint64_t sequence, uint64_t weights_version,
                      double remaining_s) {
    return MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_sample_ack()->set_sequence(sequence);
      e->mutable_sample_ack()->set_weights_version(weights_version);
      e->mutable_sample_ack()->set_remaining_seconds(remaining_s);
    });
  }

  // The Hello and the Welcome, the weights and their acknowledgement, then
  // `start`.
  void Join(const proto::Envelope& start,
            proto::Schedule schedule = proto::SCHEDULE_SYNC) {
    StartActor();
    proto::Envelope hello = LearnerReceives();
    ASSERT_TRUE(hello.has_hello());
    EXPECT_EQ(hello.hello().actor_name(), "a1");
    EXPECT_EQ(hello.hello().settings_hash(), config_.SettingsHash());
    LearnerSends(Welcome(schedule));
    learner_->StampRunId(kRunId);
    LearnerSends(Weights(0));
    proto::Envelope ack = LearnerReceives();
    ASSERT_TRUE(ack.has_weights_ack());
    EXPECT_EQ(ack.weights_ack().version(), 0u);
    EXPECT_EQ(ack.run_id(), kRunId);
    LearnerSends(start);
  }

  // The actor's next batch, checked to be a whole episode of this slot.
  proto::SampleBatch NextEpisode() {
    proto::Envelope batch = LearnerReceives();
    EXPECT_TRUE(batch.has_sample_batch());
    EXPECT_EQ(batch.sample_batch().actor_index(), kSlot);
    EXPECT_TRUE(batch.sample_batch().last_part());
    EXPECT_EQ(batch.sample_batch().samples_size(),
              batch.sample_batch().result().length());
    return batch.sample_batch();
  }

  // The actor's final ledger report; it ends the conversation.
  proto::LedgerReport FinalReport() {
    proto::Envelope report = LearnerReceives();
    EXPECT_TRUE(report.has_ledger_report());
    EXPECT_TRUE(report.ledger_report().final());
    return report.ledger_report();
  }

  ExperimentConfig config_;
  ActorOptions options_;
  SimulatedClock clock_;
  ActorParts parts_;
  ChargeRates rates_;
  std::optional<SlotPlayerFactory> players_;
  std::optional<PolicyValueNetwork> network_;  // the learner's weights
  std::unique_ptr<Socket> learner_;
  std::unique_ptr<Socket> actor_socket_;
  std::string peer_;  // the actor's routing id
  std::unique_ptr<ActorSession> session_;
  std::thread actor_;
  absl::Status status_;
  std::atomic<bool> ended_{false};
  std::atomic<bool> interrupted_{false};
  // The session holds a reference to this callable.
  std::function<bool()> interrupted_fn_ = [this] {
    return interrupted_.load();
  };
};

TEST_F(ActorSessionTest, PlaysSyncEpisodesUntilTheLearnerStopsIt) {
  Join(ModeledStart(1e6, BudgetCheck::kEveryCharge));
  const proto::SampleBatch first = NextEpisode();
  EXPECT_EQ(first.sequence(), 1u);
  EXPECT_EQ(first.episode(), 0);
  EXPECT_EQ(first.weights_version(), 0u);
  EXPECT_TRUE(first.result().finished());
  EXPECT_EQ(first.counts().episodes(), 1);
  EXPECT_EQ(first.resume_point().next_episode(), 1);

  // Sync: the learner trained on the episode; the actor plays on only with
  // the weights it trained.
  LearnerSends(Ack(1, /*weights_version=*/1, /*remaining_s=*/1e6));
  EXPECT_TRUE(ActorKeepsQuiet(0.3));
  LearnerSends(Weights(1));
  proto::Envelope weights_ack = LearnerReceives();
  ASSERT_TRUE(weights_ack.has_weights_ack());
  EXPECT_EQ(weights_ack.weights_ack().version(), 1u);
  const proto::SampleBatch second = NextEpisode();
  EXPECT_EQ(second.sequence(), 2u);
  EXPECT_EQ(second.episode(), 1);
  EXPECT_EQ(second.weights_version(), 1u);
  EXPECT_EQ(second.counts().real_steps(),
            first.samples_size() + second.samples_size());

  LearnerSends(MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_stop()->set_reason("time is up"); }));
  const proto::LedgerReport report = FinalReport();
  EXPECT_FALSE(report.departing());
  EXPECT_EQ(report.counts().episodes(), 2);
  EXPECT_EQ(report.counts().real_steps(), second.counts().real_steps());
  EXPECT_TRUE(ActorEnds().ok()) << status_;
}

TEST_F(ActorSessionTest, StopsBetweenEpisodesWhenTheAckLeavesNoBudget) {
  Join(ModeledStart(1e6, BudgetCheck::kBetweenEpisodes));
  const proto::SampleBatch first = NextEpisode();
  // The learner counted this actor as of the batch and has nothing left.
  LearnerSends(Ack(1, /*weights_version=*/0, /*remaining_s=*/0.0));
  const proto::LedgerReport report = FinalReport();
  EXPECT_FALSE(report.departing());  // the run's end, not a departure
  EXPECT_EQ(report.counts().episodes(), 1);
  EXPECT_EQ(report.counts().traces(), first.counts().traces());
  EXPECT_TRUE(ActorEnds().ok()) << status_;
}

TEST_F(ActorSessionTest, ACutEpisodeIsSentUnfinishedAtTheModeledLimit) {
  // Five traces' worth, checked before every trace: the first episode (two
  // traces a step, CartPole lasts longer than three steps) is cut.
  Join(ModeledStart(5.0, BudgetCheck::kEveryCharge));
  const proto::SampleBatch cut = NextEpisode();
  EXPECT_FALSE(cut.result().finished());
  EXPECT_EQ(cut.counts().traces(), 5);
  EXPECT_EQ(cut.counts().real_steps(), 2);
  const proto::LedgerReport report = FinalReport();
  EXPECT_FALSE(report.departing());
  EXPECT_TRUE(ActorEnds().ok()) << status_;
}

TEST_F(ActorSessionTest, AWelcomeWithAResumePointContinuesTheSlotsPlay) {
  proto::Envelope welcome = Welcome(proto::SCHEDULE_ASYNC);
  proto::PlayerResume* resume = welcome.mutable_welcome()->mutable_resume();
  resume->set_next_episode(7);
  resume->set_total_real_steps(300);
  resume->set_sigma(1.0);
  resume->mutable_counts()->set_episodes(7);
  resume->mutable_counts()->set_real_steps(300);
  resume->mutable_counts()->set_traces(600);
  StartActor();
  ASSERT_TRUE(LearnerReceives().has_hello());
  LearnerSends(welcome);
  learner_->StampRunId(kRunId);
  LearnerSends(Weights(0));
  ASSERT_TRUE(LearnerReceives().has_weights_ack());
  // The slot's earlier processes charged 600 s; this one has 5 more.
  LearnerSends(ModeledStart(5.0, BudgetCheck::kEveryCharge));
  const proto::SampleBatch batch = NextEpisode();
  EXPECT_EQ(batch.episode(), 7);
  EXPECT_EQ(batch.resume_point().next_episode(), 8);
  EXPECT_EQ(batch.counts().episodes(), 8);
  EXPECT_EQ(batch.counts().traces(), 605);
  EXPECT_FALSE(FinalReport().departing());
  EXPECT_TRUE(ActorEnds().ok()) << status_;
}

// The issue: after huge finite weights the actor sent batches of NaN.
TEST_F(ActorSessionTest, AnEpisodeTheLearnerWouldRefuseIsNotSent) {
  StartActor();
  ASSERT_TRUE(LearnerReceives().has_hello());
  LearnerSends(Welcome(proto::SCHEDULE_SYNC));
  learner_->StampRunId(kRunId);
  proto::Envelope huge = Weights(0);
  for (float& value : *huge.mutable_weights()->mutable_values()) {
    value = 3e38f;
  }
  huge.mutable_weights()->set_content_hash(
      ContentHashOf(huge.weights().values()));
  LearnerSends(huge);
  ASSERT_TRUE(LearnerReceives().has_weights_ack());
  LearnerSends(ModeledStart(1e6, BudgetCheck::kEveryCharge));
  const proto::LedgerReport report = FinalReport();
  EXPECT_EQ(report.counts().episodes(), 1);
  const absl::Status ended = ActorEnds();
  EXPECT_FALSE(ended.ok());
  EXPECT_NE(ended.message().find("is not sent: the learner would refuse it"),
            std::string::npos)
      << ended;
}

TEST_F(ActorSessionTest, ARefusalEndsTheSessionWithItsReason) {
  StartActor();
  ASSERT_TRUE(LearnerReceives().has_hello());
  LearnerSends(MakeEnvelope([](proto::Envelope* e) {
    e->mutable_refusal()->set_setting("n_mcts");
    e->mutable_refusal()->set_reason("setting n_mcts is 2, the run's is 8");
  }));
  const absl::Status status = ActorEnds();
  EXPECT_TRUE(absl::IsFailedPrecondition(status)) << status;
  EXPECT_NE(status.message().find("n_mcts is 2"), std::string::npos);
}

TEST_F(ActorSessionTest, GivesUpOnASilentLearner) {
  Join(ModeledStart(1e6, BudgetCheck::kEveryCharge));
  NextEpisode();
  // No acknowledgement ever comes; time passes only on the actor's clock.
  clock_.AdvanceWall(options_.learner_timeout_s + 1.0);
  const proto::LedgerReport report = FinalReport();
  EXPECT_TRUE(report.departing());  // it leaves before the run's end
  const absl::Status status = ActorEnds();
  EXPECT_TRUE(absl::IsUnavailable(status)) << status;
  EXPECT_NE(status.message().find("silent"), std::string::npos) << status;
}

TEST_F(ActorSessionTest, AnInterruptedActorReportsAndLeaves) {
  Join(ModeledStart(1e6, BudgetCheck::kEveryCharge), proto::SCHEDULE_ASYNC);
  NextEpisode();
  interrupted_ = true;
  // Its last episode may be cut short; the report follows it.
  proto::Envelope last = LearnerReceives();
  while (last.has_sample_batch()) last = LearnerReceives();
  ASSERT_TRUE(last.has_ledger_report());
  EXPECT_TRUE(last.ledger_report().final());
  EXPECT_TRUE(last.ledger_report().departing());
  EXPECT_TRUE(ActorEnds().ok()) << status_;
}

class ActorSessionOverTcpTest : public ActorSessionTest {
 protected:
  std::string Endpoint() override { return "tcp://127.0.0.1:*"; }
};

TEST_F(ActorSessionOverTcpTest, GivesUpWhenTheLearnerDropsTheConnection) {
  Join(ModeledStart(1e6, BudgetCheck::kEveryCharge));
  NextEpisode();
  learner_.reset();
  // A second a step, far short of learner_timeout_s: the drop, not the
  // silence, ends the session.
  for (int i = 0; i < 100 && !ended_; ++i) {
    clock_.AdvanceWall(1.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const absl::Status status = ActorEnds();
  EXPECT_TRUE(absl::IsUnavailable(status)) << status;
  EXPECT_NE(status.message().find("dropped"), std::string::npos) << status;
}

}  // namespace
}  // namespace ponder
