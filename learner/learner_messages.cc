#include "learner/learner_messages.h"

#include "absl/strings/str_cat.h"
#include "transport/convert.h"

namespace ponder {

proto::Envelope WeightsMessage(const Parameters& parameters, uint64_t version) {
  return MakeEnvelope([&](proto::Envelope* e) {
    *e->mutable_weights() = ToProto(parameters, version);
  });
}

proto::Envelope WelcomeMessage(const ActorEntry& slot, Schedule schedule,
                               const WireShape& shape, uint64_t run_id) {
  return MakeEnvelope([&](proto::Envelope* e) {
    proto::Welcome* welcome = e->mutable_welcome();
    welcome->set_actor_index(slot.index);
    welcome->set_run_id(run_id);
    if (slot.resume_point.next_episode() > 0) {
      *welcome->mutable_resume() = slot.resume_point;
    }
    welcome->set_schedule(ToProto(schedule));
    welcome->set_observation_size(shape.network.observation_size);
    welcome->set_num_actions(shape.network.num_actions);
    welcome->set_parameter_count(shape.parameter_count);
  });
}

proto::Envelope StartMessage(const BudgetMeter& budget) {
  return MakeEnvelope([&](proto::Envelope* e) {
    proto::Start* start = e->mutable_start();
    start->set_budget_kind(ToProto(budget.kind()));
    start->set_remaining_seconds(budget.Remaining());
    if (const Prices* prices = budget.prices()) {
      ToProto(prices->rates, start->mutable_rates());
    }
  });
}

proto::Envelope SampleAckMessage(uint64_t sequence, uint64_t weights_version,
                                 double remaining_seconds) {
  return MakeEnvelope([&](proto::Envelope* e) {
    proto::SampleAck* ack = e->mutable_sample_ack();
    ack->set_sequence(sequence);
    ack->set_weights_version(weights_version);
    ack->set_remaining_seconds(remaining_seconds);
  });
}

proto::Envelope StopMessage(const std::string& reason) {
  return MakeEnvelope(
      [&](proto::Envelope* e) { e->mutable_stop()->set_reason(reason); });
}

proto::Envelope RefusalMessage(const proto::Refusal& refusal) {
  return MakeEnvelope(
      [&](proto::Envelope* e) { *e->mutable_refusal() = refusal; });
}

proto::Envelope PongMessage(const proto::Pong& pong) {
  return MakeEnvelope([&](proto::Envelope* e) { *e->mutable_pong() = pong; });
}

std::optional<proto::Envelope> OtherProtocolRefusal(const RawMessage& raw) {
  proto::Envelope hello;
  if (!raw.well_formed || !hello.ParseFromString(raw.payload) ||
      !hello.has_hello() ||
      hello.protocol_version() == proto::PROTOCOL_VERSION_CURRENT) {
    return std::nullopt;
  }
  proto::Refusal refusal;
  refusal.set_setting("protocol_version");
  refusal.set_reason(absl::StrCat(
      "protocol version ", hello.protocol_version(), ", the learner speaks ",
      static_cast<int>(proto::PROTOCOL_VERSION_CURRENT)));
  return RefusalMessage(refusal);
}

}  // namespace ponder
