// Where a learner session's parts send their messages to actors. A send
// that fails is never fatal (a vanished actor may come back with a new
// Hello), and it is logged only when the loss is unexpected (actors leave on
// their own at a wall deadline), rate limited: an actor that never reads
// fills its queue and fails every send.
//
//   ActorOutbox outbox(socket, roster, state, clock);
//   PONDER_RETURN_IF_ERROR(outbox.SendTo(peer, StopMessage("time is up")));
#ifndef PONDER_LEARNER_ACTOR_OUTBOX_H_
#define PONDER_LEARNER_ACTOR_OUTBOX_H_

#include <string>

#include "absl/status/status.h"
#include "common/clock.h"
#include "common/rate_limited_log.h"
#include "learner/actor_roster.h"
#include "proto/ponder.pb.h"
#include "transport/socket.h"

namespace ponder {

class ActorOutbox {
 public:
  // All must outlive the outbox; `state` is the run's, as it changes.
  ActorOutbox(Socket* socket, const ActorRoster& roster,
              const proto::RunState& state, const Clock* clock);

  // OK even when the send failed (see above).
  absl::Status SendTo(const std::string& peer, const proto::Envelope& envelope);

 private:
  Socket* socket_;
  const ActorRoster& roster_;
  const proto::RunState& state_;
  RateLimitedLog failed_send_log_;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_ACTOR_OUTBOX_H_
