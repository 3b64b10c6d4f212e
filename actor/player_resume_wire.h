// An episode player's resume point to and from its wire message.
//
// The learner keeps each actor slot's proto::PlayerResume as it came and
// hands it back in a Welcome; only the actor knows what it means, so the
// conversion lives here, above transport/ (docs/architecture.md):
//
//   ToProto(player.resume_point(), builder.mutable_resume_point());
//   PONDER_RETURN_IF_ERROR(player.Resume(FromProto(welcome.resume())));
//
// It copies without checking; EpisodePlayer::Resume checks the point.
#ifndef PONDER_ACTOR_PLAYER_RESUME_WIRE_H_
#define PONDER_ACTOR_PLAYER_RESUME_WIRE_H_

#include "actor/episode_player.h"
#include "proto/ponder.pb.h"

namespace ponder {

void ToProto(const PlayerResumePoint& point, proto::PlayerResume* out);
PlayerResumePoint FromProto(const proto::PlayerResume& resume);

}  // namespace ponder

#endif  // PONDER_ACTOR_PLAYER_RESUME_WIRE_H_
