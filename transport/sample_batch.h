// Builds the messages an actor sends per episode (proto/ponder.proto
// SampleBatch), so the actor never spells out the wire layout: one, or
// several parts with consecutive sequence numbers when the episode has more
// samples than one message may carry (WireShape::max_part_samples).
//
//   SampleBatchBuilder builder({.sequence = 1, .episode = 0,
//                               .actor_index = 0, .weights_version = 3});
//   for (const StepRecord& step : steps) {
//     builder.AddSample(step.sample, step.traces);
//   }
//   builder.mutable_result()->set_total_return(21.0);
//   std::vector<proto::Envelope> parts =
//       builder.FinishInParts(player.counts(), shape.max_part_samples);
//   next_sequence += parts.size();
#ifndef PONDER_TRANSPORT_SAMPLE_BATCH_H_
#define PONDER_TRANSPORT_SAMPLE_BATCH_H_

#include <cstdint>
#include <vector>

#include "budget/operation_counts.h"
#include "common/sample.h"
#include "proto/ponder.pb.h"

namespace ponder {

struct SampleBatchHeader {
  uint64_t sequence = 0;         // per actor, from 1
  int64_t episode = 0;           // per actor, from 0
  int actor_index = 0;           // as the Welcome assigned
  uint64_t weights_version = 0;  // of the network that guided the episode
};

class SampleBatchBuilder {
 public:
  explicit SampleBatchBuilder(const SampleBatchHeader& header);

  // Appends the next step's target and the traces its search ran.
  void AddSample(const Sample& sample, int traces);
  // The episode's summary; length and traces_per_step are filled by Finish.
  proto::EpisodeResult* mutable_result() { return batch_->mutable_result(); }
  // Where the actor's play continues after the episode.
  proto::PlayerResume* mutable_resume_point() {
    return batch_->mutable_resume_point();
  }
  // The envelope, with the actor's operation counts at the batch's end.
  // The episode in parts of at most `max_samples_per_part` (>= 1) samples,
  // each with the actor's operation counts at the episode's end; the last
  // carries the result. An empty episode is one part.
  std::vector<proto::Envelope> FinishInParts(const OperationCounts& counts,
                                             int max_samples_per_part);
  // The episode as one message, however many samples it has.
  proto::Envelope Finish(const OperationCounts& counts);

 private:
  proto::Envelope envelope_;
  proto::SampleBatch* batch_;
  int64_t traces_ = 0;
};

}  // namespace ponder

#endif  // PONDER_TRANSPORT_SAMPLE_BATCH_H_
