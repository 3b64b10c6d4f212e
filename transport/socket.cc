#include "transport/socket.h"

#include <arpa/inet.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <utility>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "common/file_limit.h"
#include "common/status_macros.h"
#include "transport/connection_guard.h"
#include "transport/zap_handler.h"

namespace ponder {
namespace {

absl::Status ZmqError(absl::string_view what, const zmq::error_t& error) {
  return absl::UnavailableError(absl::StrCat(what, ": ", error.what()));
}

// One context per process, as ZeroMQ advises; it also lets a learner and
// its peers in one test process talk over inproc:// endpoints. Destroyed at
// exit, which waits for closed sockets to send what their linger allows
// (an actor's last batch and final report).
zmq::context_t& ProcessContext() {
  static zmq::context_t context(1);
  return context;
}

absl::Status CheckKey(absl::string_view key, absl::string_view what) {
  if (IsCurveKey(key)) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(what, " is not a Z85 CURVE key"));
}

absl::Status CheckKeyPair(const CurveKeyPair& pair) {
  PONDER_RETURN_IF_ERROR(CheckCurveAvailable());
  PONDER_RETURN_IF_ERROR(CheckKey(pair.public_key, "the own public key"));
  return CheckKey(pair.secret_key, "the own secret key");
}

// Envelope.run_id is field 14, a fixed64: tag (14 << 3) | 1. A field
// appended to a serialised message overrides an earlier value of it.
// How long a learner waits for a new connection's handshake (ZeroMQ's
// default is 30 s).
constexpr int kHandshakeMs = 10000;

constexpr char kRunIdTag = static_cast<char>((14 << 3) | 1);

void AppendRunId(uint64_t run_id, std::string* payload) {
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>(run_id >> (8 * i));
  payload->push_back(kRunIdTag);
  payload->append(bytes, sizeof(bytes));
}

}  // namespace

bool IsLocalEndpoint(absl::string_view endpoint) {
  if (absl::StartsWith(endpoint, "ipc://") ||
      absl::StartsWith(endpoint, "inproc://")) {
    return true;
  }
  if (!absl::ConsumePrefix(&endpoint, "tcp://")) return false;
  const size_t colon = endpoint.rfind(':');
  if (colon == absl::string_view::npos) return false;
  std::string host(endpoint.substr(0, colon));
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  in_addr v4;
  in6_addr v6;
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) {
    return (ntohl(v4.s_addr) >> 24) == 127;
  }
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 &&
         IN6_IS_ADDR_LOOPBACK(&v6);
}

absl::Status CheckEndpointPort(absl::string_view flag,
                               absl::string_view endpoint) {
  absl::string_view address = endpoint;
  if (!absl::ConsumePrefix(&address, "tcp://")) return absl::OkStatus();
  const size_t colon = address.rfind(':');
  if (colon == absl::string_view::npos) return absl::OkStatus();
  const absl::string_view port = address.substr(colon + 1);
  if (port.empty() || port.size() > 9 ||
      !std::all_of(port.begin(), port.end(), absl::ascii_isdigit)) {
    return absl::OkStatus();  // "*", or for ZeroMQ to refuse
  }
  int number = 0;
  if (absl::SimpleAtoi(port, &number) && number <= 65535) {
    return absl::OkStatus();
  }
  return absl::InvalidArgumentError(
      absl::StrCat(flag, "=", endpoint, ": port ", port,
                   " is out of range (0 to 65535, or * for any free one)"));
}

Socket::Socket(zmq::socket_type type, size_t max_message_bytes)
    : socket_(ProcessContext(), type),
      router_(type == zmq::socket_type::router) {
  socket_.set(zmq::sockopt::maxmsgsize,
              static_cast<int64_t>(max_message_bytes));
  socket_.set(zmq::sockopt::linger, 0);
  socket_.set(zmq::sockopt::sndhwm, kQueueMessages);
  socket_.set(zmq::sockopt::rcvhwm, kQueueMessages);
  if (router_) {
    // Report a send to a vanished peer instead of dropping it silently.
    socket_.set(zmq::sockopt::router_mandatory, 1);
    // A connection that never completes its handshake holds a descriptor
    // until then; an actor's takes milliseconds.
    socket_.set(zmq::sockopt::handshake_ivl, kHandshakeMs);
  }
}

// Out of line: ZapHandler is only declared in the header.
Socket::~Socket() = default;

absl::StatusOr<std::unique_ptr<Socket>> Socket::Bind(
    const std::string& endpoint, size_t max_message_bytes,
    const SocketSecurity& security) {
  PONDER_RETURN_IF_ERROR(CheckEndpointPort("--bind", endpoint));
  std::unique_ptr<Socket> socket(
      new Socket(zmq::socket_type::router, max_message_bytes));
  if (security.curve) {
    PONDER_RETURN_IF_ERROR(CheckKeyPair(security.own));
    if (security.authorized_keys.empty()) {
      return absl::InvalidArgumentError(
          "a CURVE learner needs at least one authorized client key");
    }
    for (const std::string& key : security.authorized_keys) {
      PONDER_RETURN_IF_ERROR(CheckKey(key, "an authorized key"));
    }
    socket->socket_.set(zmq::sockopt::curve_server, 1);
    socket->socket_.set(zmq::sockopt::curve_secretkey, security.own.secret_key);
    // Before the bind: no client may arrive while nobody guards the door.
    ZapHandlerOptions zap;
    zap.authorized_keys = security.authorized_keys;
    if (!security.authorized_keys_dir.empty()) {
      zap.reload = [dir = security.authorized_keys_dir] {
        return ReadAuthorizedKeys(dir);
      };
    }
    PONDER_ASSIGN_OR_RETURN(
        socket->zap_, ZapHandler::Start(ProcessContext(), std::move(zap)));
  }
  try {
    socket->Monitor();
    socket->socket_.bind(endpoint);
    socket->endpoint_ = socket->socket_.get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& error) {
    return ZmqError(absl::StrCat("cannot bind --bind=", endpoint), error);
  }
  return socket;
}

absl::StatusOr<std::unique_ptr<Socket>> Socket::Connect(
    const std::string& endpoint, const std::string& identity,
    size_t max_message_bytes, const SocketSecurity& security) {
  PONDER_RETURN_IF_ERROR(CheckEndpointPort("--connect", endpoint));
  std::unique_ptr<Socket> socket(
      new Socket(zmq::socket_type::dealer, max_message_bytes));
  if (security.curve) {
    PONDER_RETURN_IF_ERROR(CheckKeyPair(security.own));
    PONDER_RETURN_IF_ERROR(
        CheckKey(security.learner_public_key, "the learner's public key"));
    socket->socket_.set(zmq::sockopt::curve_serverkey,
                        security.learner_public_key);
    socket->socket_.set(zmq::sockopt::curve_publickey, security.own.public_key);
    socket->socket_.set(zmq::sockopt::curve_secretkey, security.own.secret_key);
  }
  try {
    socket->socket_.set(zmq::sockopt::routing_id, identity);
    socket->Monitor();
    socket->socket_.connect(endpoint);
    socket->endpoint_ = endpoint;
  } catch (const zmq::error_t& error) {
    return ZmqError(absl::StrCat("cannot connect --connect=", endpoint), error);
  }
  return socket;
}

absl::StatusOr<std::optional<RawMessage>> Socket::Receive(double timeout_s) {
  try {
    zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
    const long timeout_ms =
        timeout_s <= 0.0 ? 0 : static_cast<long>(std::ceil(timeout_s * 1e3));
    if (zmq::poll(&item, 1, std::chrono::milliseconds(timeout_ms)) == 0) {
      return std::nullopt;
    }
    std::vector<zmq::message_t> frames;
    do {
      zmq::message_t frame;
      if (!socket_.recv(frame, zmq::recv_flags::dontwait)) break;
      frames.push_back(std::move(frame));
    } while (socket_.get(zmq::sockopt::rcvmore));
    if (frames.empty()) return std::nullopt;
    RawMessage message;
    size_t data = 0;
    if (router_) {
      message.peer = frames[0].to_string();
      data = 1;
      // Which connection the peer speaks on, so that its drop names it.
      // (ZMQ_SRCFD is deprecated but the only way to tie the two.)
      // The data frames know it (the routing id frame does not); -1 for a
      // connection without one (inproc://).
      const int connection = zmq_msg_get(frames.back().handle(), ZMQ_SRCFD);
      if (connection >= 0) NotePeerConnection(message.peer, connection);
    }
    message.well_formed = frames.size() == data + 1;
    if (frames.size() > data) message.payload = frames[data].to_string();
    return message;
  } catch (const zmq::error_t& error) {
    // A signal (SIGTERM) interrupts the wait; the caller's loop sees it.
    if (error.num() == EINTR) return std::nullopt;
    return ZmqError("receive failed", error);
  }
}

absl::Status Socket::SendFrames(const std::string* peer,
                                const proto::Envelope& envelope) {
  std::string payload;
  if (!envelope.SerializeToString(&payload)) {
    return absl::InternalError("cannot serialise a message");
  }
  if (run_id_ != 0) AppendRunId(run_id_, &payload);
  try {
    if (peer != nullptr &&
        !socket_.send(zmq::buffer(*peer),
                      zmq::send_flags::sndmore | zmq::send_flags::dontwait)) {
      return absl::UnavailableError("send queue full");
    }
    if (!socket_.send(zmq::buffer(payload), zmq::send_flags::dontwait)) {
      PONDER_RETURN_IF_ERROR(Refusal());
      return absl::UnavailableError("send queue full");
    }
  } catch (const zmq::error_t& error) {
    return ZmqError("send failed", error);
  }
  return absl::OkStatus();
}

absl::Status Socket::Send(const proto::Envelope& envelope) {
  return SendFrames(nullptr, envelope);
}

absl::Status Socket::SendTo(const std::string& peer,
                            const proto::Envelope& envelope) {
  return SendFrames(&peer, envelope);
}

std::string Socket::endpoint() const { return endpoint_; }

absl::Status Socket::Refusal() {
  DrainMonitor();
  return refusal_;
}

void Socket::NoteHandshakeFailure(uint16_t event, uint32_t value) {
  if (router_) {
    // ZAP's own refusals are counted where they are made.
    if (zap_ != nullptr && event != ZMQ_EVENT_HANDSHAKE_FAILED_AUTH) {
      zap_->CountFailedHandshake(event, value);
    }
    return;
  }
  const std::string learner = absl::StrCat("the learner at ", endpoint_);
  if (event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL &&
      value == ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH) {
    refusal_ = absl::PermissionDeniedError(absl::StrCat(
        learner,
        " and this peer disagree on CURVE: a learner with keys needs "
        "--curve_key and --learner_key, one without keys takes neither"));
  } else if (event == ZMQ_EVENT_HANDSHAKE_FAILED_AUTH) {
    refusal_ = absl::PermissionDeniedError(
        absl::StrCat(learner, " refused this peer's key (ZAP status ", value,
                     "): the public key of --curve_key is not in its "
                     "--authorized_keys"));
  } else if (refusal_.ok()) {
    refusal_ = absl::PermissionDeniedError(absl::StrCat(
        learner,
        " broke off the CURVE handshake; check --learner_key (and that this "
        "peer has --curve_key: a learner with keys needs both)"));
  }
}

int64_t Socket::refused_connections() {
  DrainMonitor();
  return zap_ == nullptr ? 0 : zap_->denied() + zap_->failed_handshakes();
}

void Socket::Monitor() {
  // Each monitor needs its own inproc name within the process.
  static std::atomic<int> monitors{0};
  const std::string name = absl::StrCat("inproc://monitor-", ++monitors);
  const int events =
      ZMQ_EVENT_DISCONNECTED | ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL |
      ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL | ZMQ_EVENT_HANDSHAKE_FAILED_AUTH |
      (router_ ? ZMQ_EVENT_ACCEPTED : 0);
  if (zmq_socket_monitor(socket_.handle(), name.c_str(), events) != 0) {
    throw zmq::error_t();
  }
  zmq::socket_t monitor(ProcessContext(), zmq::socket_type::pair);
  monitor.set(zmq::sockopt::linger, 0);
  monitor.connect(name);
  if (router_) {
    guard_ = ConnectionGuard::Start(
        std::move(monitor), ConnectionGuard::FirstRefused(OpenFileLimit()));
  } else {
    monitor_.emplace(std::move(monitor));
  }
}

void Socket::DrainMonitor() {
  std::vector<MonitorEvent> events;
  if (guard_ != nullptr) {
    events = guard_->TakeEvents();
  } else {
    try {
      while (std::optional<MonitorEvent> event = ReadMonitorEvent(*monitor_)) {
        events.push_back(*event);
      }
    } catch (const zmq::error_t&) {
      // A monitor that fails says nothing; the silence checks still hold.
    }
  }
  for (const MonitorEvent& event : events) {
    if (event.event == ZMQ_EVENT_DISCONNECTED) {
      dropped_.push_back(static_cast<int>(event.value));
    } else {
      NoteHandshakeFailure(event.event, event.value);
    }
  }
}

std::vector<int> Socket::TakeDroppedConnections() {
  DrainMonitor();
  return std::exchange(dropped_, {});
}

bool Socket::TakeDisconnected() { return !TakeDroppedConnections().empty(); }

void Socket::NoteDroppedPeers() {
  for (int connection : TakeDroppedConnections()) {
    auto peers = peers_by_connection_.find(connection);
    if (peers == peers_by_connection_.end()) continue;
    for (const std::string& peer : peers->second) {
      disconnected_peers_.push_back(peer);
      connection_of_peer_.erase(peer);
    }
    peers_by_connection_.erase(peers);
  }
}

void Socket::NotePeerConnection(const std::string& peer, int connection) {
  // A drop reported before this message is an older connection's.
  NoteDroppedPeers();
  auto known = connection_of_peer_.find(peer);
  if (known != connection_of_peer_.end()) {
    if (known->second == connection) return;
    peers_by_connection_[known->second].erase(peer);
  }
  connection_of_peer_[peer] = connection;
  peers_by_connection_[connection].insert(peer);
}

std::vector<std::string> Socket::TakeDisconnectedPeers() {
  NoteDroppedPeers();
  return std::exchange(disconnected_peers_, {});
}

void Socket::SetLinger(double seconds) {
  socket_.set(zmq::sockopt::linger, static_cast<int>(seconds * 1000));
}

}  // namespace ponder
