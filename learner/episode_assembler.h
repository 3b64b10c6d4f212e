// Puts an episode sent in several SampleBatch parts (proto/ponder.proto)
// back together before the learner treats it as an episode.
//
//   EpisodeAssembler assembler(shape);
//   absl::StatusOr<const proto::SampleBatch*> episode =
//       assembler.Add(actor_index, batch);
//   if (!episode.ok()) { count a bad message; }
//   else if (*episode != nullptr) { use **episode: one whole episode }
//
// A single-part batch (part 0, last_part) is the episode itself. Parts of
// an (actor, episode) must come in order (0, 1, ...), all for the same
// episode and weights, and add up to at most the time limit; the assembled
// episode then passes ValidateEpisode (transport/validation.h). Anything
// else is an InvalidArgument error naming it, and that actor's pending
// parts are dropped. Batches are expected to have passed DecodeEnvelope.
#ifndef PONDER_LEARNER_EPISODE_ASSEMBLER_H_
#define PONDER_LEARNER_EPISODE_ASSEMBLER_H_

#include <map>

#include "absl/status/statusor.h"
#include "proto/ponder.pb.h"
#include "transport/wire_shape.h"

namespace ponder {

class EpisodeAssembler {
 public:
  // `shape` must outlive the assembler.
  explicit EpisodeAssembler(const WireShape& shape);

  // The whole episode once `batch` completes it (either `&batch` or the
  // assembler's own copy, valid until the next Add for that actor), nullptr
  // while parts are outstanding, or the error.
  absl::StatusOr<const proto::SampleBatch*> Add(
      int actor, const proto::SampleBatch& batch);

  // Samples held in incomplete episodes.
  int pending_samples() const;

 private:
  absl::Status Append(const proto::SampleBatch& batch,
                      proto::SampleBatch* episode) const;

  const WireShape& shape_;
  // Per actor index: the parts so far (the last part's fields are those of
  // the newest part) or, once completed, the episode last returned.
  std::map<int, proto::SampleBatch> pending_;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_EPISODE_ASSEMBLER_H_
