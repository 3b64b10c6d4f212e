// Attacks on a real learner over TCP loopback while a real actor plays
// (issue "Trust nothing on the wire"): strangers that are never admitted,
// and an impostor that is admitted as an actor and then lies. Each attacked
// run is compared with the same run (flags and seed) without the attack:
// the learner stays up, the run finishes with byte-identical episodes.csv
// and learner.csv and the same modeled budget, every impossible message is
// counted, the learner's peak memory stays under a stated bound and its log
// is not flooded.
//
// Deterministic: a sync schedule with a modeled budget, which only the
// actors' work advances, so the same seed gives the same run however busy
// the attack keeps the learner (tests/e2e/crash_test.cc relies on it too).
// The attacks land while the run goes on: each is followed by a Ping whose
// Pong proves the learner has handled it, and the run is checked to be
// still under way after that.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "budget/cost_profile.h"
#include "budget/operation_counts.h"
#include "common/clock.h"
#include "gtest/gtest.h"
#include "proto/ponder.pb.h"
#include "rundir/run_reader.h"
#include "settings/experiment_config.h"
#include "tests/e2e/cluster.h"
#include "tests/testing/sanitizers.h"
#include "transport/convert.h"
#include "transport/sample_batch.h"
#include "transport/socket.h"
#include "transport/validation.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

// The learner's peak memory: measured 19 MiB without an attack and 27 MiB
// with the strangers' (a Release build); a learner that kept what
// strangers send, or took in the 64 MB message, passes the bound. Under
// ASan add its quarantine of freed memory (256 MiB) and shadow memory:
// measured 381-392 MiB without an attack, 382-447 MiB with one.
constexpr int64_t kMaxLearnerRssKiB = (kAsan ? 768 : 80) * 1024;
// An attacked learner's log: its ordinary lines and a few about the attack.
// One line per message of the attack would be thousands.
constexpr int kMaxLogLines = 200;

// Sync, also with two actor slots. Long enough (about 15 wall seconds) for the
// attacks to land while the run goes on.
std::vector<std::string> RunFlags(int actors) {
  return {absl::StrCat("--actors=", actors),
          "--schedule=sync",
          "--env=cartpole",
          "--n_mcts=4",
          "--seed=11",
          "--budget_kind=modeled",
          "--cost_profile=paper2019",
          "--budget=1500s"};
}

// Waits until the learner log holds `text` (or 60 s pass, more under ASan).
bool AwaitLog(const Cluster& cluster, const std::string& text) {
  const double give_up = MonotonicSeconds() + 60.0 * kHangGuardScale;
  while (MonotonicSeconds() < give_up) {
    if (absl::StrContains(cluster.LearnerLog(), text)) return true;
    absl::SleepFor(absl::Milliseconds(20));
  }
  return false;
}

// A learner with `slots` actor slots and a real actor, which it has
// welcomed to slot 0; returns the actor's position in the cluster.
int StartRun(Cluster& cluster, int slots) {
  cluster.StartLearner(RunFlags(slots));
  const int actor = cluster.StartActor(RunFlags(slots));
  EXPECT_TRUE(AwaitLog(cluster, "welcomed")) << cluster.LearnerLog();
  return actor;
}

// The run's settings, as the learner wrote them to config.json.
ExperimentConfig RunConfig(const Cluster& cluster) {
  absl::StatusOr<ExperimentConfig> config = ReadRunConfig(cluster.run_dir());
  EXPECT_TRUE(config.ok()) << config.status();
  return config.value_or(ExperimentConfig());
}

// Whether progress.json says the run is under way. Called a second after
// the attack's last Pong: progress.json is at most half a second old, so
// the learner was still running after it handled the attack.
bool StillRunning(const Cluster& cluster) {
  absl::SleepFor(absl::Seconds(1));
  absl::StatusOr<Json> progress = ParseJson(cluster.ReadText("progress.json"));
  return progress.ok() &&
         JsonGet<std::string>(*progress, "state").value_or("") == "running";
}

// What the two runs of a comparison leave behind.
struct Outcome {
  int exit_code = -1;
  int64_t peak_rss_kib = -1;  // the learner's, sampled until it exits
  std::string episodes;       // episodes.csv
  std::string learner_rows;   // learner.csv
  Json summary;
  Json budget;
  int log_lines = 0;
  double wall_s = 0.0;
  // The attack's messages that the learner must count as bad.
  int64_t expected_bad = 0;
};

// Waits for the run's end and reads what it left; `actor` is the real one.
Outcome Finish(Cluster& cluster, int actor, double started_s) {
  Outcome outcome;
  const double give_up = MonotonicSeconds() + 300.0 * kHangGuardScale;
  while (MonotonicSeconds() < give_up) {
    outcome.peak_rss_kib =
        std::max(outcome.peak_rss_kib, cluster.LearnerPeakRssKiB());
    std::optional<int> code = cluster.learner().WaitFor(0.1);
    if (code.has_value()) {
      outcome.exit_code = *code;
      break;
    }
  }
  outcome.wall_s = MonotonicSeconds() - started_s;
  outcome.episodes = cluster.ReadText("episodes.csv");
  outcome.learner_rows = cluster.ReadText("learner.csv");
  outcome.summary = cluster.ReadJson("summary.json");
  outcome.budget = cluster.ReadJson("budget.json");
  const std::vector<absl::string_view> lines =
      absl::StrSplit(cluster.LearnerLog(), '\n', absl::SkipEmpty());
  outcome.log_lines = static_cast<int>(lines.size());
  EXPECT_EQ(cluster.WaitActor(actor), 0) << cluster.ActorLog(actor);
  EXPECT_EQ(outcome.exit_code, 0) << cluster.LearnerLog();
  return outcome;
}

int64_t BadMessages(const Outcome& outcome) {
  return JsonGet<int64_t>(outcome.summary, "bad_messages").value_or(-1);
}

// Each process's operations in budget.json and what the modeled clock
// charged for them (their wall and CPU seconds differ from run to run).
std::string ModeledWork(const Json& budget) {
  std::string work;
  absl::StatusOr<const Json*> processes = JsonGetArray(budget, "processes");
  EXPECT_TRUE(processes.ok()) << processes.status();
  if (!processes.ok()) return work;
  for (const Json& process : **processes) {
    absl::StrAppend(&work, DumpJson(process["name"]), " ",
                    DumpJson(process["modeled"]), " ",
                    DumpJson(process["operations"]), "\n");
  }
  return absl::StrCat(work, "total ", DumpJson(budget["total"]["modeled"]));
}

// The attacked run ended as the one without the attack did.
void ExpectUnaffected(const Outcome& baseline, const Outcome& attacked) {
  EXPECT_EQ(attacked.exit_code, 0);
  EXPECT_TRUE(JsonGet<bool>(attacked.summary, "finished").value_or(false));
  EXPECT_TRUE(JsonGet<bool>(baseline.summary, "finished").value_or(false));
  EXPECT_FALSE(baseline.episodes.empty());
  EXPECT_EQ(attacked.episodes, baseline.episodes) << "episodes.csv";
  EXPECT_EQ(attacked.learner_rows, baseline.learner_rows) << "learner.csv";
  for (const char* key : {"final_performance", "episodes", "updates", "traces",
                          "real_steps", "weights_version"}) {
    EXPECT_EQ(DumpJson(attacked.summary[key]), DumpJson(baseline.summary[key]))
        << key;
  }
  EXPECT_EQ(DumpJson(attacked.budget["elapsed_s"]),
            DumpJson(baseline.budget["elapsed_s"]));
  EXPECT_EQ(ModeledWork(attacked.budget), ModeledWork(baseline.budget));
  EXPECT_GT(attacked.peak_rss_kib, 0);
  EXPECT_LT(attacked.peak_rss_kib, kMaxLearnerRssKiB);
  EXPECT_LT(attacked.log_lines, kMaxLogLines);
  // An honest actor's messages are never taken for bad ones.
  EXPECT_EQ(BadMessages(baseline), 0);
}

void Print(const char* scenario, const Outcome& baseline,
           const Outcome& attacked) {
  std::printf(
      "%s: learner peak RSS %.1f MiB (baseline %.1f, bound %lld), "
      "bad_messages %lld (baseline %lld), log lines %d (baseline %d), "
      "wall %.1f s (baseline %.1f)\n",
      scenario, attacked.peak_rss_kib / 1024.0, baseline.peak_rss_kib / 1024.0,
      static_cast<long long>(kMaxLearnerRssKiB / 1024),
      static_cast<long long>(BadMessages(attacked)),
      static_cast<long long>(BadMessages(baseline)), attacked.log_lines,
      baseline.log_lines, attacked.wall_s, baseline.wall_s);
}

// The run without the attack, then with it (`run(attack)`).
void CompareWithBaseline(const char* scenario, Outcome (*run)(bool)) {
  const Outcome baseline = run(/*attack=*/false);
  const Outcome attacked = run(/*attack=*/true);
  ExpectUnaffected(baseline, attacked);
  EXPECT_EQ(BadMessages(attacked), attacked.expected_bad);
  Print(scenario, baseline, attacked);
}

proto::Envelope HelloFrom(const ExperimentConfig& config,
                          const std::string& name) {
  return MakeEnvelope([&](proto::Envelope* e) {
    e->mutable_hello()->set_actor_name(name);
    e->mutable_hello()->set_settings_hash(config.SettingsHash());
    ToProto(config.AgreedSettings(), e->mutable_hello()->mutable_settings());
  });
}

proto::Envelope PingOf(uint64_t nonce) {
  return MakeEnvelope(
      [&](proto::Envelope* e) { e->mutable_ping()->set_nonce(nonce); });
}

// Knobs of one made-up episode, each of which an attack sets to a lie.
struct EpisodeLie {
  uint64_t sequence = 1;
  int actor_index = 0;
  float value = 1.0f;
  float observation = 0.01f;  // every value of every observation
  double total_return = 10.0;
  int64_t traces = -1;  // counts.traces; -1: what the samples ran
};

// A finished cartpole episode (terminated before the time limit) whose
// numbers are honest except for what `lie` says.
proto::Envelope Episode(const EpisodeLie& lie) {
  constexpr int kSteps = 10;
  constexpr int kTracesPerStep = 4;  // the run's n_mcts
  SampleBatchBuilder builder({.sequence = lie.sequence,
                              .episode = 0,
                              .actor_index = lie.actor_index,
                              .weights_version = 0});
  for (int i = 0; i < kSteps; ++i) {
    builder.AddSample(
        {std::vector<float>(4, lie.observation), {0.5f, 0.5f}, lie.value},
        kTracesPerStep);
  }
  builder.mutable_result()->set_total_return(lie.total_return);
  builder.mutable_result()->set_finished(true);
  builder.mutable_result()->set_terminated(true);
  builder.mutable_resume_point()->set_total_real_steps(kSteps);
  builder.mutable_resume_point()->set_sigma(1.0);
  OperationCounts counts;
  counts.traces =
      lie.traces >= 0 ? lie.traces : int64_t{kTracesPerStep} * kSteps;
  counts.real_steps = kSteps;
  counts.episodes = 1;
  return builder.Finish(counts);
}

proto::Envelope Ledger(double cpu_plan_s, bool final) {
  return MakeEnvelope([&](proto::Envelope* e) {
    e->mutable_ledger_report()->mutable_cpu()->set_plan(cpu_plan_s);
    e->mutable_ledger_report()->set_final(final);
  });
}

// A raw DEALER of a stranger, which reads what the learner answers.
class Stranger {
 public:
  Stranger(zmq::context_t& context, const std::string& endpoint,
           const std::string& identity)
      : socket_(context, zmq::socket_type::dealer) {
    socket_.set(zmq::sockopt::routing_id, identity);
    socket_.set(zmq::sockopt::linger, 0);
    // Liveness, not timing: a learner that takes nothing for two minutes
    // has stopped.
    socket_.set(zmq::sockopt::sndtimeo, 120000);
    socket_.set(zmq::sockopt::rcvtimeo, 2000);
    socket_.connect(endpoint);
  }

  bool Send(const std::string& bytes) {
    return socket_.send(zmq::buffer(bytes), zmq::send_flags::none).has_value();
  }
  bool Send(const proto::Envelope& envelope) {
    return Send(envelope.SerializeAsString());
  }
  // Reads what has arrived without waiting.
  void Drain() {
    zmq::message_t reply;
    while (socket_.recv(reply, zmq::recv_flags::dontwait)) Note(reply);
  }
  // The Pong to `nonce`, once everything sent before the Ping was handled;
  // the Ping is repeated in case the learner's queue to this peer was full
  // of refusals. nullopt if the learner fell silent for two minutes.
  std::optional<proto::Pong> AwaitPong(uint64_t nonce) {
    for (int attempt = 0; attempt < 60; ++attempt) {
      if (!Send(PingOf(nonce))) return std::nullopt;
      zmq::message_t reply;
      while (socket_.recv(reply)) {
        std::optional<proto::Pong> pong = Note(reply);
        if (pong.has_value() && pong->nonce() == nonce) return pong;
      }
    }
    return std::nullopt;
  }
  int welcomes() const { return welcomes_; }
  int refusals() const { return refusals_; }

 private:
  std::optional<proto::Pong> Note(const zmq::message_t& reply) {
    proto::Envelope envelope;
    if (!envelope.ParseFromArray(reply.data(), reply.size())) {
      return std::nullopt;
    }
    welcomes_ += envelope.has_welcome() ? 1 : 0;
    refusals_ += envelope.has_refusal() ? 1 : 0;
    if (envelope.has_pong()) return envelope.pong();
    return std::nullopt;
  }

  zmq::socket_t socket_;
  int welcomes_ = 0;
  int refusals_ = 0;
};

// A Pong for a peer that was never admitted says that the learner is
// alive, nothing more.
void ExpectBarePong(Stranger& stranger, uint64_t nonce) {
  const std::optional<proto::Pong> pong = stranger.AwaitPong(nonce);
  ASSERT_TRUE(pong.has_value()) << "the learner stopped answering";
  proto::Pong bare;
  bare.set_nonce(nonce);
  EXPECT_EQ(pong->SerializeAsString(), bare.SerializeAsString())
      << pong->DebugString();
}

constexpr int kFakeActors = 1000;
constexpr int kFakesAtOnce = 100;
constexpr int kRepeaters = 8;
constexpr int kRepeatedHellos = 1200;
constexpr int kEachUnadmitted = 100;  // batches, reports and acks each

// Every message a stranger sends; returns how many the learner must count
// as bad (all but Hellos and Pings).
int64_t AttackAsStrangers(const Cluster& cluster,
                          const ExperimentConfig& config) {
  zmq::context_t context;
  const proto::Envelope hello = HelloFrom(config, "stranger");
  uint64_t nonce = 0;
  int welcomes = 0;
  int refusals = 0;
  // 1,000 fake actors with the run's settings, a hundred at a time.
  for (int first = 0; first < kFakeActors; first += kFakesAtOnce) {
    std::vector<std::unique_ptr<Stranger>> fakes;
    for (int i = first; i < first + kFakesAtOnce; ++i) {
      fakes.push_back(std::make_unique<Stranger>(context, cluster.endpoint(),
                                                 absl::StrCat("fake-", i)));
      EXPECT_TRUE(
          fakes.back()->Send(HelloFrom(config, absl::StrCat("fake-", i))));
    }
    for (auto& fake : fakes) {
      ExpectBarePong(*fake, ++nonce);
      welcomes += fake->welcomes();
      refusals += fake->refusals();
    }
  }
  EXPECT_EQ(refusals, kFakeActors);
  // Eight connections saying Hello over and over.
  std::vector<std::unique_ptr<Stranger>> repeaters;
  for (int i = 0; i < kRepeaters; ++i) {
    repeaters.push_back(std::make_unique<Stranger>(
        context, cluster.endpoint(), absl::StrCat("repeater-", i)));
  }
  for (int n = 0; n < kRepeatedHellos; ++n) {
    for (auto& repeater : repeaters) {
      EXPECT_TRUE(repeater->Send(hello));
      if (n % 32 == 0) repeater->Drain();
    }
  }
  for (auto& repeater : repeaters) {
    ExpectBarePong(*repeater, ++nonce);
    welcomes += repeater->welcomes();
  }
  EXPECT_EQ(welcomes, 0) << "a stranger was admitted";

  // What only an admitted actor may send, and lies on top.
  Stranger stranger(context, cluster.endpoint(), "stranger");
  int64_t bad = 0;
  for (int i = 0; i < kEachUnadmitted; ++i) {
    EXPECT_TRUE(
        stranger.Send(Episode({.sequence = static_cast<uint64_t>(i) + 1})));
    EXPECT_TRUE(stranger.Send(Ledger(/*cpu_plan_s=*/1.0, /*final=*/i % 2)));
    EXPECT_TRUE(stranger.Send(MakeEnvelope([&](proto::Envelope* e) {
      e->mutable_weights_ack()->set_version(i);
    })));
    bad += 3;
    if (i % 16 == 0) stranger.Drain();
  }
  EXPECT_TRUE(stranger.Send(Ledger(/*cpu_plan_s=*/1e6, /*final=*/true)));
  EXPECT_TRUE(stranger.Send(Episode({.total_return = 1e300})));
  EXPECT_TRUE(stranger.Send(Episode({.value = 3e38f})));
  bad += 3;
  ExpectBarePong(stranger, ++nonce);
  EXPECT_EQ(stranger.welcomes(), 0);

  // Far beyond the socket's limit: ZeroMQ drops the connection on reading
  // the size, before the learner sees anything.
  Stranger huge(context, cluster.endpoint(), "huge");
  EXPECT_TRUE(huge.Send(std::string(size_t{64} << 20, 'x')));
  static_assert((size_t{64} << 20) > kSocketMaxBytes);
  // The learner still answers others.
  ExpectBarePong(stranger, ++nonce);
  return bad;
}

Outcome StrangerRun(bool attack) {
  const double started_s = MonotonicSeconds();
  Cluster cluster(attack ? "strangers" : "strangers_baseline");
  int64_t expected_bad = 0;
  // Once the real actor holds the run's only slot, a stranger with the
  // right settings is refused, never admitted.
  const int actor = StartRun(cluster, /*slots=*/1);
  if (attack) {
    expected_bad = AttackAsStrangers(cluster, RunConfig(cluster));
    EXPECT_TRUE(StillRunning(cluster))
        << "the run ended before the attack did; it proves nothing";
  }
  Outcome outcome = Finish(cluster, actor, started_s);
  outcome.expected_bad = expected_bad;
  return outcome;
}

TEST(AttackTest, StrangersChangeNothingInTheRun) {
  CompareWithBaseline("strangers", StrangerRun);
}

// A peer admitted as an actor that plays nothing: it says Hello, holds
// weights, stays heard (Pings), and sends its final report on Stop. With
// `lie`, it sends impossible messages in between.
class Impostor {
 public:
  Impostor(const Cluster& cluster, const ExperimentConfig& config,
           const WireShape& shape)
      : config_(config), shape_(shape) {
    absl::StatusOr<std::unique_ptr<Socket>> socket =
        Socket::Connect(cluster.endpoint(), "impostor", shape.socket_max_bytes);
    EXPECT_TRUE(socket.ok()) << socket.status();
    socket_ = *std::move(socket);
  }

  // Until the run has started; false if it never did.
  bool Join() {
    Send(HelloFrom(config_, "impostor"));
    return Pump([&] { return started_; });
  }

  // The impossible messages; returns how many there were.
  int64_t Lie() {
    const std::vector<proto::Envelope> lies = {
        Episode({.sequence = 1, .actor_index = index_, .value = 3e38f}),
        Episode({.sequence = 2, .actor_index = index_, .observation = 3e38f}),
        Episode({.sequence = 3, .actor_index = index_, .observation = -3e38f}),
        Episode({.sequence = 4, .actor_index = index_, .total_return = 1e300}),
        Ledger(/*cpu_plan_s=*/1e6, /*final=*/false),
        Episode({.sequence = 5,
                 .actor_index = index_,
                 .traces = int64_t{1000000000000}}),
        // Back from what it claimed before, and still far too many.
        Episode({.sequence = 6,
                 .actor_index = index_,
                 .traces = int64_t{500000000000}}),
    };
    for (const proto::Envelope& lie : lies) Send(lie);
    return static_cast<int64_t>(lies.size());
  }

  // The learner's state once it handled everything sent before.
  std::optional<proto::Pong> Ping() {
    const uint64_t nonce = ++nonce_;
    Send(PingOf(nonce));
    pong_.reset();
    if (!Pump([&] { return pong_.has_value() && pong_->nonce() == nonce; })) {
      return std::nullopt;
    }
    return pong_;
  }

  // Until Stop, then the final report with `counts` (an actor that played
  // nothing by default).
  bool PlayOut(const OperationCounts& counts = OperationCounts()) {
    if (!Pump([&] { return stopped_; })) return false;
    proto::Envelope report = Ledger(/*cpu_plan_s=*/0.0, /*final=*/true);
    ToProto(counts, report.mutable_ledger_report()->mutable_counts());
    Send(report);
    return true;
  }

  void Send(const proto::Envelope& envelope) {
    const absl::Status sent = socket_->Send(envelope);
    EXPECT_TRUE(sent.ok()) << sent;
  }
  int index() const { return index_; }

 private:
  // Takes the learner's messages until `done`, acknowledging weights and
  // pinging every second so that the learner keeps hearing from it; false
  // after five minutes (more under ASan).
  template <typename Done>
  bool Pump(Done done) {
    const double give_up = MonotonicSeconds() + 300.0 * kHangGuardScale;
    double next_ping = MonotonicSeconds() + 1.0;
    while (!done()) {
      if (MonotonicSeconds() > give_up) return false;
      if (MonotonicSeconds() > next_ping) {
        next_ping += 1.0;
        Send(PingOf(0));
      }
      absl::StatusOr<std::optional<RawMessage>> raw = socket_->Receive(0.1);
      if (!raw.ok() || !raw->has_value()) continue;
      absl::StatusOr<proto::Envelope> envelope =
          DecodeEnvelope((*raw)->payload, shape_, Receiver::kActor);
      EXPECT_TRUE(envelope.ok()) << envelope.status();
      if (!envelope.ok()) continue;
      if (envelope->has_welcome()) {
        index_ = envelope->welcome().actor_index();
        socket_->StampRunId(envelope->welcome().run_id());
      } else if (envelope->has_refusal()) {
        ADD_FAILURE() << "refused: " << envelope->refusal().reason();
        return false;
      } else if (envelope->has_weights()) {
        Send(MakeEnvelope([&](proto::Envelope* e) {
          e->mutable_weights_ack()->set_version(envelope->weights().version());
        }));
      } else if (envelope->has_start()) {
        started_ = true;
      } else if (envelope->has_stop()) {
        stopped_ = true;
      } else if (envelope->has_pong() && envelope->pong().nonce() != 0) {
        pong_ = envelope->pong();
      }
    }
    return true;
  }

  const ExperimentConfig& config_;
  const WireShape& shape_;
  std::unique_ptr<Socket> socket_;
  int index_ = -1;
  bool started_ = false;
  bool stopped_ = false;
  uint64_t nonce_ = 0;
  std::optional<proto::Pong> pong_;
};

Outcome ImpostorRun(bool lie) {
  const double started_s = MonotonicSeconds();
  Cluster cluster(lie ? "impostor" : "impostor_baseline");
  int64_t expected_bad = 0;
  // The real actor takes slot 0, so that both runs play it alike.
  const int actor = StartRun(cluster, /*slots=*/2);
  const ExperimentConfig config = RunConfig(cluster);
  absl::StatusOr<WireShape> shape = WireShape::For(config);
  EXPECT_TRUE(shape.ok()) << shape.status();
  Impostor impostor(cluster, config, *shape);
  EXPECT_TRUE(impostor.Join()) << cluster.LearnerLog();
  if (lie) {
    expected_bad = impostor.Lie();
    std::optional<proto::Pong> pong = impostor.Ping();
    EXPECT_TRUE(pong.has_value()) << cluster.LearnerLog();
    EXPECT_EQ(pong.value_or(proto::Pong()).state(), proto::RUN_STATE_RUNNING)
        << "the run ended before the lies arrived; they prove nothing";
  }
  EXPECT_TRUE(impostor.PlayOut()) << cluster.LearnerLog();
  Outcome outcome = Finish(cluster, actor, started_s);
  outcome.expected_bad = expected_bad;
  // The impostor's final report was taken: the learner did not wait out
  // the grace for it.
  EXPECT_TRUE(absl::StrContains(cluster.LearnerLog(), "actor-1 has stopped"))
      << cluster.LearnerLog();
  return outcome;
}

TEST(AttackTest, AnAdmittedImpostorsLiesChangeNothingInTheRun) {
  CompareWithBaseline("impostor", ImpostorRun);
}

}  // namespace
}  // namespace ponder

namespace ponder {
namespace {

// Charges no peer can inflate (issue 28), with an impostor admitted beside
// a real actor: CartPole, n_mcts 8, the paper's prices.
std::vector<std::string> ChargeRunFlags(const std::string& budget_kind,
                                        const std::string& budget) {
  return {"--actors=2",
          "--schedule=sync",
          "--env=cartpole",
          "--n_mcts=8",
          "--seed=11",
          "--budget_kind=" + budget_kind,
          "--cost_profile=paper2019",
          "--budget=" + budget};
}

constexpr int kForgedSteps = 200;  // CartPole's time limit
constexpr int kTraces = 8;         // the run's n_mcts

// A made-up finished episode of 200 steps of 8 traces whose search counts
// are `search` (traces, path_steps, model_steps, evaluations).
proto::Envelope ForgedEpisode(uint64_t sequence, int actor_index,
                              const OperationCounts& search) {
  SampleBatchBuilder builder({.sequence = sequence,
                              .episode = 0,
                              .actor_index = actor_index,
                              .weights_version = 0});
  for (int i = 0; i < kForgedSteps; ++i) {
    builder.AddSample({std::vector<float>(4, 0.01f), {0.5f, 0.5f}, 1.0f},
                      kTraces);
  }
  builder.mutable_result()->set_total_return(kForgedSteps);
  builder.mutable_result()->set_finished(true);
  builder.mutable_resume_point()->set_total_real_steps(kForgedSteps);
  builder.mutable_resume_point()->set_sigma(1.0);
  OperationCounts counts = search;
  counts.real_steps = kForgedSteps;
  counts.episodes = 1;
  return builder.Finish(counts);
}

// The most search a fixed-rule episode of `steps` steps of `traces` traces
// can do (learner/claim_checks.h): the j-th trace at step t walks j - t
// actions, one model step and one evaluation a trace, one for the root.
OperationCounts MostSearch(int64_t steps, int64_t traces) {
  OperationCounts most;
  most.traces = steps * traces;
  most.path_steps =
      most.traces * (most.traces + 1) / 2 - traces * steps * (steps - 1) / 2;
  most.model_steps = most.traces;
  most.evaluations = most.traces + 1;
  most.real_steps = steps;
  most.episodes = 1;
  return most;
}

ChargeRates Paper2019CartPole() {
  absl::StatusOr<CostProfile> profile = CostProfile::Load("paper2019");
  EXPECT_TRUE(profile.ok()) << profile.status();
  absl::StatusOr<ChargeRates> rates =
      profile->RatesFor("cartpole", 0.0, /*traces_per_step=*/8);
  EXPECT_TRUE(rates.ok()) << rates.status();
  return rates.value_or(ChargeRates{});
}

double ModeledTotal(const Json& budget, const std::string& name) {
  for (const Json& process : budget["processes"]) {
    if (process["name"] == name)
      return process["modeled"]["total"].get<double>();
  }
  ADD_FAILURE() << name << " not in budget.json";
  return -1.0;
}

OperationCounts Operations(const Json& budget, const std::string& name) {
  OperationCounts counts;
  for (const Json& process : budget["processes"]) {
    if (process["name"] != name) continue;
    const Json& o = process["operations"];
    counts.traces = o["traces"].get<int64_t>();
    counts.path_steps = o["path_steps"].get<int64_t>();
    counts.model_steps = o["model_steps"].get<int64_t>();
    counts.evaluations = o["evaluations"].get<int64_t>();
    counts.real_steps = o["real_steps"].get<int64_t>();
    counts.episodes = o["episodes"].get<int64_t>();
  }
  return counts;
}

// A run of two slots: a real actor in the first, an impostor admitted to
// the second.
class ChargeRun {
 public:
  ChargeRun(const std::string& name, const std::string& budget_kind,
            const std::string& budget)
      : cluster_(name) {
    cluster_.StartLearner(ChargeRunFlags(budget_kind, budget));
    actor_ = cluster_.StartActor(ChargeRunFlags(budget_kind, budget));
    EXPECT_TRUE(AwaitLog(cluster_, "welcomed")) << cluster_.LearnerLog();
    config_ = RunConfig(cluster_);
    absl::StatusOr<WireShape> shape = WireShape::For(config_);
    EXPECT_TRUE(shape.ok()) << shape.status();
    shape_ = shape.value_or(WireShape());
    impostor_.emplace(cluster_, config_, shape_);
    EXPECT_TRUE(impostor_->Join()) << cluster_.LearnerLog();
  }

  Impostor& impostor() { return *impostor_; }
  const Cluster& cluster() const { return cluster_; }
  const ExperimentConfig& config() const { return config_; }

  // The learner's state once it handled what the impostor sent.
  proto::Pong Ping() {
    std::optional<proto::Pong> pong = impostor_->Ping();
    EXPECT_TRUE(pong.has_value()) << cluster_.LearnerLog();
    return pong.value_or(proto::Pong());
  }

  // The impostor's final report claims `counts`; the run must end well,
  // with the one lie counted. Returns budget.json.
  Json Finish(const OperationCounts& counts = OperationCounts()) {
    EXPECT_TRUE(impostor_->PlayOut(counts)) << cluster_.LearnerLog();
    EXPECT_EQ(cluster_.WaitLearner(300), 0) << cluster_.LearnerLog();
    EXPECT_EQ(cluster_.WaitActor(actor_), 0) << cluster_.ActorLog(actor_);
    const Json summary = cluster_.ReadJson("summary.json");
    EXPECT_EQ(summary["bad_messages"], 1);
    EXPECT_EQ(summary["finished"], true);
    return cluster_.ReadJson("budget.json");
  }

 private:
  Cluster cluster_;
  int actor_ = -1;
  ExperimentConfig config_;
  WireShape shape_;
  std::optional<Impostor> impostor_;
};

// The issue: one batch of 200 plausible samples whose counts sat at the old
// bound (2.9 million evaluations) was charged 9,171 modeled seconds, 30x a
// 300 s budget. It is refused now; one at the new bound is taken and
// charged what a search of its size can cost; the run goes on. An honest
// actor's episodes are measured against the same bound.
TEST(AttackTest, NoEpisodeIsChargedMoreThanASearchOfItsSizeCanCost) {
  ChargeRun run("forged_charges", "modeled", "300s");
  Impostor& impostor = run.impostor();

  const ChargeRates rates = Paper2019CartPole();
  const OperationCounts most = MostSearch(kForgedSteps, kTraces);
  OperationCounts old_bound = most;
  const int64_t traces = most.traces;
  old_bound.evaluations = traces * (traces + kForgedSteps) + kForgedSteps;
  old_bound.path_steps = old_bound.evaluations;
  old_bound.model_steps = old_bound.evaluations;
  std::printf("forged episode at the old bound: %.0f modeled s\n",
              rates.Seconds(old_bound));
  impostor.Send(ForgedEpisode(1, impostor.index(), old_bound));
  impostor.Send(ForgedEpisode(2, impostor.index(), most));
  const proto::Pong pong = run.Ping();
  EXPECT_EQ(pong.state(), proto::RUN_STATE_RUNNING) << "one batch ended it";
  EXPECT_LT(pong.time_s(), run.config().budget_seconds);
  const Json budget = run.Finish(most);
  const double forged = ModeledTotal(budget, "actor-1");
  EXPECT_NEAR(forged, rates.Seconds(most), 1e-6);

  // The honest actor's episodes, each against the most an episode of its
  // length could claim; its evaluations per trace from its totals.
  absl::StatusOr<std::vector<EpisodeRow>> rows =
      ReadEpisodes(run.cluster().run_dir());
  ASSERT_TRUE(rows.ok()) << rows.status();
  const OperationCounts honest_total = Operations(budget, "actor-0");
  const double evaluations_per_trace =
      static_cast<double>(honest_total.evaluations) / honest_total.traces;
  double honest_s = 0.0;
  double bound_s = 0.0;
  int episodes = 0;
  for (const EpisodeRow& row : *rows) {
    if (row.actor != "actor-0") continue;
    const int64_t length = row.result.length();
    OperationCounts honest;
    honest.traces = length * kTraces;
    honest.path_steps = std::llround(row.result.mean_depth() * honest.traces);
    honest.model_steps = honest.traces;
    honest.evaluations = std::llround(evaluations_per_trace * honest.traces);
    honest.real_steps = length;
    honest.episodes = 1;
    const OperationCounts bound = MostSearch(length, kTraces);
    EXPECT_LE(honest.path_steps, bound.path_steps) << "episode " << row.episode;
    honest_s += rates.Seconds(honest);
    bound_s += rates.Seconds(bound);
    ++episodes;
  }
  ASSERT_GT(episodes, 0);
  std::printf(
      "modeled: forged episode charged %.2f s (the bound of 200 x 8 traces); "
      "honest actor-0: %d episodes, %.2f s each on average, the bound of "
      "the same episodes %.2f s (x%.2f); its whole charge %.2f s\n",
      forged, episodes, honest_s / episodes, bound_s / episodes,
      bound_s / honest_s, ModeledTotal(budget, "actor-0"));
}

// The issue: under a CPU budget a report could claim the learner's cores x
// the wall time passed (a 40 CPU-second run stopped after 7.5 s on 2
// cores). A report claiming two cores' worth is refused now; the run goes
// on to spend its budget.
TEST(AttackTest, ACpuReportClaimsAtMostOneCoreOfItsActor) {
  const double started_s = MonotonicSeconds();
  ChargeRun run("forged_cpu", "cpu", "3s");
  // Two cores since the learner began: before, on this host's 2 cores or
  // more, it was taken.
  const double passed_s = MonotonicSeconds() - started_s;
  run.impostor().Send(
      Ledger(/*cpu_plan_s=*/2.0 * passed_s + 3.0, /*final=*/false));
  EXPECT_EQ(run.Ping().state(), proto::RUN_STATE_RUNNING)
      << "one report ended it";
  const Json budget = run.Finish();
  // The honest actor against the bound: its CPU seconds over its wall
  // seconds (more than 1.1 x wall + 2 s would be refused).
  const Json& honest = budget["processes"][1];
  const double cpu_s = honest["cpu"]["total"].get<double>();
  const double wall_s = honest["wall"]["total"].get<double>();
  EXPECT_LE(cpu_s, 1.1 * wall_s + 2.0);
  std::printf(
      "cpu: forged report of %.1f s refused; the run spent %.2f s of CPU; "
      "honest actor-0 %.2f s CPU in %.2f s wall, the bound %.2f s\n",
      2.0 * passed_s + 3.0, budget["elapsed_s"].get<double>(), cpu_s, wall_s,
      1.1 * wall_s + 2.0);
}

}  // namespace
}  // namespace ponder
