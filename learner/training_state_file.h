// The learner's training-state file (proto/checkpoint.proto): one
// TrainingState behind a format version and a checksum, written atomically,
// and the packed form of the samples it holds.
//
//   PONDER_RETURN_IF_ERROR(WriteTrainingState(path, state));
//   PONDER_ASSIGN_OR_RETURN(proto::TrainingState state,
//                           ReadTrainingState(path));
//
// The checksum covers the serialised body, so a file torn by a crash or
// changed on disk is refused before anything in it is believed. Only
// TrainingSchedule (learner/training_schedule.h SaveState, LoadState) needs
// this; it checks the contents against its configuration.
#ifndef PONDER_LEARNER_TRAINING_STATE_FILE_H_
#define PONDER_LEARNER_TRAINING_STATE_FILE_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/sample.h"
#include "proto/checkpoint.pb.h"

namespace ponder {

// Writes `path + ".tmp"` and renames it over `path`.
absl::Status WriteTrainingState(const std::string& path,
                                const proto::TrainingState& state);
// NotFound if missing; DataLoss naming the problem if the file is not a
// training state, is truncated or corrupt, or has another format version.
absl::StatusOr<proto::TrainingState> ReadTrainingState(const std::string& path);

void AppendSample(const Sample& sample, proto::SampleBlock* block);
// The samples in order. DataLoss naming `what` unless the block holds
// whole samples of `observation_size` observations and `num_actions` policy
// entries, all finite, and loss weights (none, or one each per sample) in
// [0, 1].
absl::StatusOr<std::vector<Sample>> SamplesFromBlock(
    const proto::SampleBlock& block, int observation_size, int num_actions,
    const std::string& what);

}  // namespace ponder

#endif  // PONDER_LEARNER_TRAINING_STATE_FILE_H_
