#include "transport/handshake_monitor.h"

#include <zmq.h>

#include <atomic>
#include <cstring>
#include <iterator>
#include <vector>
#include <zmq_addon.hpp>

#include "absl/strings/str_cat.h"

namespace ponder {

bool HandshakeFailure::mechanism_mismatch() const {
  return event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL &&
         value == ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH;
}

bool HandshakeFailure::cryptographic() const {
  return event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL &&
         (value == ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC ||
          value == ZMQ_PROTOCOL_ERROR_ZMTP_KEY_EXCHANGE);
}

absl::StatusOr<zmq::socket_t> MonitorHandshakes(zmq::context_t& context,
                                                zmq::socket_t* watched) {
  static std::atomic<int> monitors{0};
  const std::string address =
      absl::StrCat("inproc://ponder.handshakes.", monitors++);
  if (zmq_socket_monitor(watched->handle(), address.c_str(),
                         ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL |
                             ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL |
                             ZMQ_EVENT_HANDSHAKE_FAILED_AUTH) != 0) {
    return absl::InternalError(
        absl::StrCat("cannot watch handshakes: ", zmq_strerror(zmq_errno())));
  }
  zmq::socket_t events(context, zmq::socket_type::pair);
  events.set(zmq::sockopt::linger, 0);
  events.connect(address);
  return events;
}

std::optional<HandshakeFailure> ReadHandshakeFailure(zmq::socket_t& events) {
  std::vector<zmq::message_t> frames;
  if (!zmq::recv_multipart(events, std::back_inserter(frames),
                           zmq::recv_flags::dontwait) ||
      frames.empty() || frames[0].size() < 6) {
    return std::nullopt;
  }
  HandshakeFailure failure;
  const char* data = static_cast<const char*>(frames[0].data());
  std::memcpy(&failure.event, data, sizeof failure.event);
  std::memcpy(&failure.value, data + sizeof failure.event,
              sizeof failure.value);
  return failure;
}

}  // namespace ponder
