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
// buffer without limit, and a ROUTER cuts the connections that would leave
// its process too few descriptors for its files
// (transport/connection_guard.h).
//
// With a SocketSecurity that has `curve` set, the connection is CURVE
// (encrypted, and authenticated both ways): the learner's ROUTER admits only
// the authorized client keys (transport/zap_handler.h), and a peer only
// talks to the learner holding the server key it was given. Without it,
// anyone who reaches the endpoint can join; IsLocalEndpoint tells the
// endpoints only this host reaches.
//
//   PONDER_ASSIGN_OR_RETURN(auto learner,
//                           Socket::Bind("tcp://*:5555", max, security));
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
#include "absl/strings/string_view.h"
#include "proto/ponder.pb.h"
#include "transport/curve_keys.h"

namespace ponder {

class ConnectionGuard;  // transport/connection_guard.h
class ZapHandler;       // transport/zap_handler.h

struct RawMessage {
  std::string peer;     // routing id of the sender (ROUTER only)
  std::string payload;  // the encoded Envelope
  // False if the frames were not one payload (plus the routing id); the
  // payload is then the first data frame and should be counted as bad.
  bool well_formed = true;
};

// How a socket authenticates its peers; the default is not at all.
struct SocketSecurity {
  bool curve = false;
  CurveKeyPair own = {};  // this socket's key pair
  // Connect: the learner's public key; a server with another key is not
  // spoken to.
  std::string learner_public_key = {};
  // Bind: the public keys of the clients admitted, and the directory they
  // were read from (ReadAuthorizedKeys), if any: it is reread while the
  // socket lives, so that keys can be added and removed (zap_handler.h).
  std::vector<std::string> authorized_keys = {};
  std::string authorized_keys_dir = {};
};

// True for endpoints no other host can reach: ipc://, inproc:// and tcp://
// on a loopback address (127.0.0.0/8, ::1). "*", 0.0.0.0, host names and
// interface names are not.
bool IsLocalEndpoint(absl::string_view endpoint);

// InvalidArgument, naming `flag` (e.g. "--bind"), for a tcp:// endpoint
// whose port is a number above 65535: ZeroMQ would take it modulo 65536
// and listen or connect elsewhere without a word. Bind and Connect check it.
absl::Status CheckEndpointPort(absl::string_view flag,
                               absl::string_view endpoint);

class Socket {
 public:
  // A ROUTER bound to `endpoint` (e.g. "tcp://*:5555"). ZMQ_MAXMSGSIZE is
  // `max_message_bytes`. A CURVE server runs a ZAP handler while it lives,
  // so only one can exist in a process at a time.
  static absl::StatusOr<std::unique_ptr<Socket>> Bind(
      const std::string& endpoint, size_t max_message_bytes,
      const SocketSecurity& security = {});
  // A DEALER connecting to `endpoint` with routing id `identity`. ZeroMQ
  // connects (and reconnects) in the background, so this succeeds before a
  // learner exists; a peer the learner refuses just never hears from it.
  static absl::StatusOr<std::unique_ptr<Socket>> Connect(
      const std::string& endpoint, const std::string& identity,
      size_t max_message_bytes, const SocketSecurity& security = {});
  ~Socket();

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

  // DEALER: PermissionDenied, saying why, once the learner has refused this
  // peer's handshake (ZeroMQ then stops trying and sends fail); OK
  // otherwise. A learner holding another key than --learner_key just drops
  // the connection, which looks like no learner at all.
  absl::Status Refusal();

  // Connections a CURVE learner refused so far: unauthorized keys and
  // failed handshakes (0 without CURVE).
  int64_t refused_connections();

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

  // Declared first so that it outlives socket_: with no handler bound,
  // libzmq would admit any CURVE client.
  std::unique_ptr<ZapHandler> zap_;
  zmq::socket_t socket_;
  bool router_;
  std::string endpoint_;
  // Starts the monitor of this socket's disconnects and failed handshakes.
  void Monitor();
  // Reads the monitor's events: drops into dropped_, failed handshakes to
  // NoteHandshakeFailure.
  void DrainMonitor();
  // ROUTER: counted (and logged) by zap_; DEALER: kept as refusal_.
  void NoteHandshakeFailure(uint16_t event, uint32_t value);
  // Drains the monitor: the connections that dropped, by file descriptor.
  std::vector<int> TakeDroppedConnections();
  // ROUTER: moves the peers of dropped connections to disconnected_peers_.
  void NoteDroppedPeers();
  void NotePeerConnection(const std::string& peer, int connection);

  uint64_t run_id_ = 0;
  // Receives the socket's events: a DEALER's, read when asked; a ROUTER's
  // guard reads them as they come and cuts the connections the learner
  // cannot afford (transport/connection_guard.h).
  std::optional<zmq::socket_t> monitor_;
  std::unique_ptr<ConnectionGuard> guard_;
  std::vector<int> dropped_;  // connections dropped, not yet taken
  absl::Status refusal_;      // DEALER: why the learner refused it
  // ROUTER: the connection each peer was last heard on, and back.
  std::map<std::string, int> connection_of_peer_;
  std::map<int, std::set<std::string>> peers_by_connection_;
  std::vector<std::string> disconnected_peers_;
};

}  // namespace ponder

#endif  // PONDER_TRANSPORT_SOCKET_H_
