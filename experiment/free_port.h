// A TCP port on 127.0.0.1 that nothing listens on right now, for a learner
// that `ponder run` starts on loopback.
//
//   PONDER_ASSIGN_OR_RETURN(int port, FreeLoopbackPort());
//
// The kernel picks the port (bind to port 0); it is released before the
// learner binds it, so another process could take it in between. That race
// is harmless here: the learner then fails to bind and `ponder run` reports
// the learner's error.
#ifndef PONDER_EXPERIMENT_FREE_PORT_H_
#define PONDER_EXPERIMENT_FREE_PORT_H_

#include "absl/status/statusor.h"

namespace ponder {

absl::StatusOr<int> FreeLoopbackPort();

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_FREE_PORT_H_
