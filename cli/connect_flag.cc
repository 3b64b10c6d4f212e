#include "cli/connect_flag.h"

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "common/status_macros.h"
#include "transport/socket.h"

ABSL_FLAG(std::string, connect, "",
          "The learner's endpoint, e.g. tcp://learner:5555.");

namespace ponder::cli {

absl::StatusOr<std::string> ConnectEndpointFromFlag() {
  std::string endpoint = absl::GetFlag(FLAGS_connect);
  if (endpoint.empty()) {
    return absl::InvalidArgumentError(
        "--connect must name the learner's endpoint, e.g. "
        "--connect=tcp://127.0.0.1:5555");
  }
  PONDER_RETURN_IF_ERROR(CheckEndpointPort("--connect", endpoint));
  return endpoint;
}

}  // namespace ponder::cli
