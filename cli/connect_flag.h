// --connect, the learner endpoint `ponder actor` and `ponder probe` connect
// to. Defined once here because a flag name can only be defined once per
// binary.
#ifndef PONDER_CLI_CONNECT_FLAG_H_
#define PONDER_CLI_CONNECT_FLAG_H_

#include <string>

#include "absl/flags/declare.h"
#include "absl/status/statusor.h"

ABSL_DECLARE_FLAG(std::string, connect);

namespace ponder::cli {

// --connect, or InvalidArgument naming the flag when it is empty.
absl::StatusOr<std::string> ConnectEndpointFromFlag();

}  // namespace ponder::cli

#endif  // PONDER_CLI_CONNECT_FLAG_H_
