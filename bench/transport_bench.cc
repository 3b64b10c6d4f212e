// What the actor/learner protocol costs: encoding and validating an
// episode's samples and a set of weights, a batch's round trip over a real
// loopback socket, and how many samples per second the learner can absorb
// (decode, validate, convert, store) on one core; the loopback ones with
// and without CURVE (argument 1 and 0). CartPole shapes (4
// observations, 2 actions, the paper's 4-256-256-3 network, 200-step
// episodes).
#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <string>

#include "learner/replay_buffer.h"
#include "net/network.h"
#include "settings/experiment_config.h"
#include "transport/convert.h"
#include "transport/curve_keys.h"
#include "transport/sample_batch.h"
#include "transport/socket.h"
#include "transport/validation.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

constexpr int kSteps = 200;

const WireShape& Shape() {
  static const WireShape shape = *WireShape::For(ExperimentConfig());
  return shape;
}

proto::Envelope Episode() {
  SampleBatchBuilder builder({.sequence = 1});
  for (int t = 0; t < kSteps; ++t) {
    builder.AddSample(
        {{0.01f * t, -0.02f, 0.03f, 0.5f}, {0.375f, 0.625f}, 200.0f - t},
        /*traces=*/8);
  }
  builder.mutable_result()->set_finished(true);
  builder.mutable_result()->set_total_return(kSteps);
  return builder.Finish(OperationCounts());
}

void BM_LearnerAbsorbsEpisode(benchmark::State& state) {
  const std::string bytes = Episode().SerializeAsString();
  ReplayBuffer buffer(5000);
  for (auto _ : state) {
    absl::StatusOr<proto::Envelope> envelope =
        DecodeEnvelope(bytes, Shape(), Receiver::kLearner);
    for (const proto::Sample& sample : envelope->sample_batch().samples()) {
      buffer.Add(FromProto(sample));
    }
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
  state.SetBytesProcessed(state.iterations() * bytes.size());
}
BENCHMARK(BM_LearnerAbsorbsEpisode);

void BM_ActorEncodesEpisode(benchmark::State& state) {
  const proto::Envelope episode = Episode();
  for (auto _ : state) {
    benchmark::DoNotOptimize(episode.SerializeAsString());
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_ActorEncodesEpisode);

void BM_WeightsEncodeAndValidate(benchmark::State& state) {
  PolicyValueNetwork network = *PolicyValueNetwork::Create(Shape().network, 1);
  for (auto _ : state) {
    const std::string bytes = MakeEnvelope([&](proto::Envelope* e) {
                                *e->mutable_weights() =
                                    ToProto(network.parameters(), 1);
                              }).SerializeAsString();
    absl::StatusOr<proto::Envelope> decoded =
        DecodeEnvelope(bytes, Shape(), Receiver::kActor);
    benchmark::DoNotOptimize(decoded.ok());
  }
  state.SetBytesProcessed(state.iterations() * 4 * Shape().parameter_count);
}
BENCHMARK(BM_WeightsEncodeAndValidate);

// A learner and a connected actor over loopback TCP; with `curve`, the
// actor holds an authorized key pair, as under `ponder learner
// --curve_key`.
struct LoopbackPair {
  std::unique_ptr<Socket> learner;
  std::unique_ptr<Socket> actor;
};

LoopbackPair Connected(bool curve) {
  SocketSecurity server;
  SocketSecurity client;
  if (curve) {
    const CurveKeyPair learner_keys = *GenerateCurveKeyPair();
    const CurveKeyPair actor_keys = *GenerateCurveKeyPair();
    server = {.curve = true,
              .own = learner_keys,
              .authorized_keys = {actor_keys.public_key}};
    client = {.curve = true,
              .own = actor_keys,
              .learner_public_key = learner_keys.public_key};
  }
  LoopbackPair pair;
  pair.learner =
      *Socket::Bind("tcp://127.0.0.1:*", Shape().socket_max_bytes, server);
  pair.actor = *Socket::Connect(pair.learner->endpoint(), "bench-actor",
                                Shape().socket_max_bytes, client);
  return pair;
}

// An episode's batch from a DEALER to a ROUTER over loopback TCP, validated
// there, and its acknowledgement back: the messaging an actor pays per
// episode under the sync schedule, excluding training.
void BM_EpisodeRoundTripLoopback(benchmark::State& state) {
  LoopbackPair pair = Connected(state.range(0) == 1);
  const proto::Envelope episode = Episode();
  const proto::Envelope ack = MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_sample_ack()->set_sequence(1); });
  for (auto _ : state) {
    (void)pair.actor->Send(episode);
    std::optional<RawMessage> received = *pair.learner->Receive(5.0);
    absl::StatusOr<proto::Envelope> decoded =
        DecodeEnvelope(received->payload, Shape(), Receiver::kLearner);
    benchmark::DoNotOptimize(decoded.ok());
    (void)pair.learner->SendTo(received->peer, ack);
    benchmark::DoNotOptimize(pair.actor->Receive(5.0));
  }
  state.SetItemsProcessed(state.iterations() * kSteps);
}
BENCHMARK(BM_EpisodeRoundTripLoopback)->Arg(0)->Arg(1)->UseRealTime();

// A set of weights from the learner to an actor and the actor's Ack back:
// the largest message, where encryption costs most.
void BM_WeightsRoundTripLoopback(benchmark::State& state) {
  LoopbackPair pair = Connected(state.range(0) == 1);
  PolicyValueNetwork network = *PolicyValueNetwork::Create(Shape().network, 1);
  const proto::Envelope weights = MakeEnvelope([&](proto::Envelope* e) {
    *e->mutable_weights() = ToProto(network.parameters(), 1);
  });
  const proto::Envelope ack = MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_weights_ack()->set_version(1); });
  // The learner learns the actor's routing id from its first message.
  (void)pair.actor->Send(ack);
  const std::string peer = (*pair.learner->Receive(5.0))->peer;
  for (auto _ : state) {
    (void)pair.learner->SendTo(peer, weights);
    benchmark::DoNotOptimize(pair.actor->Receive(5.0));
    (void)pair.actor->Send(ack);
    benchmark::DoNotOptimize(pair.learner->Receive(5.0));
  }
  state.SetBytesProcessed(state.iterations() * 4 * Shape().parameter_count);
}
BENCHMARK(BM_WeightsRoundTripLoopback)->Arg(0)->Arg(1)->UseRealTime();

}  // namespace
}  // namespace ponder

BENCHMARK_MAIN();
