// Checks every incoming message before anything uses it.
//
// A message is refused when it does not parse, carries another protocol
// version or no body, is larger than the experiment allows, is not a message
// this side accepts, or holds sizes that do not match the environment and
// network, non-finite numbers or out-of-range values. Callers log the error,
// count it (summary.json's "bad_messages") and drop the message:
//
//   absl::StatusOr<proto::Envelope> envelope =
//       DecodeEnvelope(bytes, shape, Receiver::kLearner);
//   if (!envelope.ok()) { ++bad_messages; log(envelope.status()); continue; }
#ifndef PONDER_TRANSPORT_VALIDATION_H_
#define PONDER_TRANSPORT_VALIDATION_H_

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "proto/ponder.pb.h"
#include "transport/wire_shape.h"

namespace ponder {

// Who receives: each side accepts only the messages the other side sends.
enum class Receiver { kLearner, kActor };

// Parses and validates one message; InvalidArgument says what is wrong.
absl::StatusOr<proto::Envelope> DecodeEnvelope(absl::string_view bytes,
                                               const WireShape& shape,
                                               Receiver receiver);

// A SampleBatch is checked per message (sizes, each sample's numbers against
// the environment's ranges, at most max_part_samples samples); a whole
// episode, whether one message (part 0 and last_part) or the parts put
// together by learner/episode_assembler.h, by ValidateEpisode below. Each
// refusal names the field and the bound it breaks.

// The checks of a whole episode: its result against the samples it
// summarises (length, traces_per_step, finished and terminated against the
// time limit), total_return within the reward range times the length, and
// with return value targets each finished episode's targets within the
// reward range times the steps left.
absl::Status ValidateEpisode(const proto::SampleBatch& episode,
                             const WireShape& shape);

// The checks after parsing, for messages built in memory.
absl::Status ValidateEnvelope(const proto::Envelope& envelope,
                              const WireShape& shape, Receiver receiver);

}  // namespace ponder

#endif  // PONDER_TRANSPORT_VALIDATION_H_
