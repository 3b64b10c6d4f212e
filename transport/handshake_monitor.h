// Failed ZeroMQ handshakes of one socket, read from its monitor: how the
// learner counts peers it refused before ZAP (transport/zap_handler.h) and
// how a peer learns that the learner refused it (transport/socket.h).
//
//   zmq::socket_t events = MonitorHandshakes(context, &socket);
//   while (std::optional<HandshakeFailure> failure =
//              ReadHandshakeFailure(events)) { ... }
#ifndef PONDER_TRANSPORT_HANDSHAKE_MONITOR_H_
#define PONDER_TRANSPORT_HANDSHAKE_MONITOR_H_

#include <cstdint>
#include <optional>
#include <string>
#include <zmq.hpp>

#include "absl/status/statusor.h"

namespace ponder {

struct HandshakeFailure {
  // ZMQ_EVENT_HANDSHAKE_FAILED_{NO_DETAIL,PROTOCOL,AUTH}.
  uint16_t event = 0;
  // PROTOCOL: a ZMQ_PROTOCOL_ERROR_* code; AUTH: the ZAP status code.
  uint32_t value = 0;

  bool mechanism_mismatch() const;
  bool cryptographic() const;
};

// A PAIR socket in `context` receiving `watched`'s failed handshakes. Call
// from the thread that uses `watched`, before it binds or connects.
absl::StatusOr<zmq::socket_t> MonitorHandshakes(zmq::context_t& context,
                                                zmq::socket_t* watched);

// The next failure already reported, without waiting; nullopt if none.
std::optional<HandshakeFailure> ReadHandshakeFailure(zmq::socket_t& events);

}  // namespace ponder

#endif  // PONDER_TRANSPORT_HANDSHAKE_MONITOR_H_
