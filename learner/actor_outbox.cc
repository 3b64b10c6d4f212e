#include "learner/actor_outbox.h"

#include "absl/strings/str_cat.h"
#include "learner/learner_parts.h"

namespace ponder {

ActorOutbox::ActorOutbox(Socket* socket, const ActorRoster& roster,
                         const proto::RunState& state, const Clock* clock)
    : socket_(socket),
      roster_(roster),
      state_(state),
      failed_send_log_(clock) {}

absl::Status ActorOutbox::SendTo(const std::string& peer,
                                 const proto::Envelope& envelope) {
  absl::Status status = socket_->SendTo(peer, envelope);
  const ActorEntry* actor = roster_.Find(peer);
  const bool expected = state_ == proto::RUN_STATE_FINISHING ||
                        actor == nullptr || actor->final_report ||
                        actor->departed;
  if (!status.ok() && !expected) {
    failed_send_log_.Record(
        kLearnerLog, absl::StrCat("could not send to ", actor->name, ": ",
                                  status.message()));
  }
  return absl::OkStatus();
}

}  // namespace ponder
