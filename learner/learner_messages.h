// The messages a learner sends (proto/ponder.proto), built in one place so
// the session reads as the conversation it holds.
//
//   PONDER_RETURN_IF_ERROR(socket->SendTo(peer, StopMessage("time is up")));
//   if (std::optional<proto::Envelope> refusal = OtherProtocolRefusal(raw))
//     PONDER_RETURN_IF_ERROR(socket->SendTo(raw.peer, *refusal));
#ifndef PONDER_LEARNER_LEARNER_MESSAGES_H_
#define PONDER_LEARNER_LEARNER_MESSAGES_H_

#include <cstdint>
#include <optional>
#include <string>

#include "budget/budget_meter.h"
#include "settings/experiment_config.h"
#include "learner/actor_roster.h"
#include "net/parameters.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"
#include "transport/socket.h"
#include "transport/wire_shape.h"

namespace ponder {

proto::Envelope WeightsMessage(const Parameters& parameters, uint64_t version);
// Says where the slot's play continues if it was played before.
proto::Envelope WelcomeMessage(const ActorEntry& slot, Schedule schedule,
                               const WireShape& shape, uint64_t run_id);
// What the actors are told when the budget runs: its kind, what is left and
// the prices they charge themselves at (modeled budgets).
proto::Envelope StartMessage(const BudgetMeter& budget);
proto::Envelope SampleAckMessage(uint64_t sequence, uint64_t weights_version,
                                 double remaining_seconds);
proto::Envelope StopMessage(const std::string& reason);
proto::Envelope RefusalMessage(const proto::Refusal& refusal);
proto::Envelope PongMessage(const proto::Pong& pong);

// For a Hello of another protocol version (which validation drops), the
// Refusal that tells its actor why instead of letting it time out.
std::optional<proto::Envelope> OtherProtocolRefusal(const RawMessage& raw);

}  // namespace ponder

#endif  // PONDER_LEARNER_LEARNER_MESSAGES_H_
