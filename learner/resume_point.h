// Reads and writes a learner's resume point (proto/resume_point.proto): the
// session's state at an intermediate checkpoint or a stop, which
// `ponder learner --resume` continues from together with the training state
// it names.
//
//   PONDER_RETURN_IF_ERROR(WriteResumePoint(directory.resume_state(), state));
//   PONDER_ASSIGN_OR_RETURN(proto::SessionState state,
//                           ReadResumePoint(directory.resume_state()));
//   RunWriter::Reopen(dir, MarkOf(state));  // refused unless it is dir's
//
// The file carries a format version and a checksum, and is replaced
// atomically, so a run killed while writing keeps the previous point and a
// damaged file is refused with an error naming it.
#ifndef PONDER_LEARNER_RESUME_POINT_H_
#define PONDER_LEARNER_RESUME_POINT_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "proto/resume_point.pb.h"
#include "rundir/run_writer.h"

namespace ponder {

absl::Status WriteResumePoint(const std::string& path,
                              const proto::SessionState& state);
// NotFound if there is none (a run killed before its first checkpoint).
absl::StatusOr<proto::SessionState> ReadResumePoint(const std::string& path);

// The run and the place in its records that a resume point belongs to, and
// back.
RunMark MarkOf(const proto::SessionState& state);
void SetMark(const RunMark& mark, proto::SessionState* state);

}  // namespace ponder

#endif  // PONDER_LEARNER_RESUME_POINT_H_
