// One ZeroMQ socket carrying Envelopes: the learner's ROUTER or a peer's
// DEALER.
//
// The learner binds a single ROUTER endpoint (one port to expose); actors and
// probes connect DEALERs, each with its own routing id so the learner can
// address it and a reconnect keeps its identity. Sends never block: the
// protocol's acknowledgements keep every queue short. All sockets of a
// process share one ZeroMQ context, so "inproc://name" endpoints connect a
// learner and its peers inside one process (tests do). Every peer's queue
// is bounded (kQueueMessages each way), so no peer can make a process
// buffer without limit.
//
//   PONDER_ASSIGN_OR_RETURN(auto learner, Socket::Bind("tcp://*:5555", max));
//   PONDER_ASSIGN_OR_RETURN(std::optional<RawMessage> message,
//                           learner->Receive(/*timeout_s=*/0.01));
//   if (message) PONDER_RETURN_IF_ERROR(learner->SendTo(message->peer, reply));
#ifndef PONDER_TRANSPORT_SOCKET_H_
#define PONDER_TRANSPORT_SOCKET_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "proto/ponder.pb.h"

namespace ponder {

struct RawMessage {
  std::string peer;     // routing id of the sender (ROUTER only)
  std::string payload;  // the encoded Envelope
  // False if the frames were not one payload (plus the routing id); the
  // payload is then the first data frame and should be counted as bad.
  bool well_formed = true;
};

class Socket {
 public:
  // A ROUTER bound to `endpoint` (e.g. "tcp://*:5555"). ZMQ_MAXMSGSIZE is
  // `max_message_bytes`.
  static absl::StatusOr<std::unique_ptr<Socket>> Bind(
      const std::string& endpoint, size_t max_message_bytes);
  // A DEALER connecting to `endpoint` with routing id `identity`. ZeroMQ
  // connects (and reconnects) in the background, so this succeeds before a
  // learner exists.
  static absl::StatusOr<std::unique_ptr<Socket>> Connect(
      const std::string& endpoint, const std::string& identity,
      size_t max_message_bytes);

  // Waits up to `timeout_s` for one message; nullopt if none came or a
  // signal interrupted the wait.
  absl::StatusOr<std::optional<RawMessage>> Receive(double timeout_s);

  // DEALER: sends to the learner.
  absl::Status Send(const proto::Envelope& envelope);
  // ROUTER: sends to the peer with routing id `peer`; an error if that peer
  // is gone.
  absl::Status SendTo(const std::string& peer, const proto::Envelope& envelope);

  // The endpoint actually bound (resolves a "*" port), or the one connected.
  std::string endpoint() const;

  // How long queued messages may still be sent after the socket closes.
  void SetLinger(double seconds);

  // From now on every message sent carries Envelope.run_id = `run_id`
  // (proto/ponder.proto), whatever the envelope says.
  void StampRunId(uint64_t run_id) { run_id_ = run_id; }

  // DEALER: whether the connection to the learner dropped since the last
  // call (its process died or restarted). Reconnection is automatic; the
  // caller decides what a drop means.
  bool TakeDisconnected();
  // ROUTER: the peers whose connection dropped since the last call (their
  // process died, or will reconnect), as far as they were heard from.
  std::vector<std::string> TakeDisconnectedPeers();

  // Messages a peer may have queued in either direction.
  static constexpr int kQueueMessages = 64;

 private:
  Socket(zmq::socket_type type, size_t max_message_bytes);
  absl::Status SendFrames(const std::string* peer,
                          const proto::Envelope& envelope);

  zmq::socket_t socket_;
  bool router_;
  std::string endpoint_;
  // Starts the monitor of this socket's disconnect events.
  void Monitor();
  // Drains the monitor: the connections that dropped, by file descriptor.
  std::vector<int> TakeDroppedConnections();
  // ROUTER: moves the peers of dropped connections to disconnected_peers_.
  void NoteDroppedPeers();
  void NotePeerConnection(const std::string& peer, int connection);

  uint64_t run_id_ = 0;
  // Receives the socket's disconnect events.
  std::optional<zmq::socket_t> monitor_;
  // ROUTER: the connection each peer was last heard on, and back.
  std::map<std::string, int> connection_of_peer_;
  std::map<int, std::set<std::string>> peers_by_connection_;
  std::vector<std::string> disconnected_peers_;
};

}  // namespace ponder

#endif  // PONDER_TRANSPORT_SOCKET_H_
