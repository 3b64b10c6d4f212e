// The on-disk checkpoint: network shape, parameters and Adam state.
//
// Format (all integers and floats little-endian, as the host stores them):
//   bytes  0..7   magic "PONDCKPT"
//   u32           format version (kCheckpointFormatVersion)
//   i32 x 4       observation_size, num_actions, hidden_units, hidden_layers
//   u64           parameter count P
//   u64           parameters version
//   i64           Adam step count
//   f32 x P       parameters, then f32 x P Adam m, then f32 x P Adam v
//   u64           Checksum64 (common/checksum.h) of every byte before it
// Readers check size, magic, format version, checksum and shape and say
// which one failed. Version 2 changed only the checksum (version 1's was a
// word-wise FNV-1a); version 1 files are refused, saying so.
//
//   PONDER_RETURN_IF_ERROR(WriteCheckpoint(path, checkpoint));
//   PONDER_ASSIGN_OR_RETURN(Checkpoint loaded, ReadCheckpoint(path));
#ifndef PONDER_NET_CHECKPOINT_H_
#define PONDER_NET_CHECKPOINT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "net/network.h"
#include "net/parameters.h"

namespace ponder {

inline constexpr uint32_t kCheckpointFormatVersion = 2;

struct Checkpoint {
  NetworkOptions shape;
  Parameters parameters;
  std::vector<float> adam_m;
  std::vector<float> adam_v;
  int64_t adam_step = 0;
};

// Writes to a temporary file next to `path`, then renames it over `path`, so
// readers never see a partial checkpoint. Vectors must all have
// parameter-count length for `shape`.
absl::Status WriteCheckpoint(const std::string& path,
                             const Checkpoint& checkpoint);
// NotFound if missing; DataLoss if truncated, corrupt or of another format.
absl::StatusOr<Checkpoint> ReadCheckpoint(const std::string& path);

// The same format in memory, for files that embed a checkpoint
// (learner/training_schedule.h SaveState). `path` names the bytes' origin in
// errors.
absl::StatusOr<std::string> EncodeCheckpoint(const Checkpoint& checkpoint);
absl::StatusOr<Checkpoint> DecodeCheckpoint(const std::string& bytes,
                                            const std::string& path);

}  // namespace ponder

#endif  // PONDER_NET_CHECKPOINT_H_
