// The learner's gatekeeper for CURVE: a ZAP handler (ZeroMQ RFC 27) that
// admits only clients whose public key is authorized, on a thread of its
// own.
//
// libzmq asks the handler bound at inproc://zeromq.zap.01 of the socket's
// context about every CURVE client that completes the key exchange; with no
// handler bound it would admit anyone who knows the server's public key, so
// Socket::Bind starts one before binding and keeps it until the socket is
// closed. The socket's owner also reports the handshakes that failed before
// ZAP (a peer without keys, or one holding the wrong learner public key),
// which it reads from the socket's monitor. Refusals are logged, at most one
// line per kLogEvery, and counted; the counts are logged when the handler
// stops. Given a way to read the keys again, the handler rereads them (at
// most every reload_every, when a client arrives), so a key added to or
// removed from the learner's directory admits or refuses the next client
// without a restart; connections already admitted stay.
//
//   PONDER_ASSIGN_OR_RETURN(
//       std::unique_ptr<ZapHandler> zap,
//       ZapHandler::Start(context, {.authorized_keys = keys,
//                                   .reload = [] {
//                                     return ReadAuthorizedKeys(dir);
//                                   }}));
//   ... router.bind(...) ...
//   zap->CountFailedHandshake(event, value);  // from the router's monitor
//   zap->denied();  // clients refused so far
#ifndef PONDER_TRANSPORT_ZAP_HANDLER_H_
#define PONDER_TRANSPORT_ZAP_HANDLER_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>
#include <zmq.hpp>

#include "absl/status/statusor.h"

namespace ponder {

struct ZapHandlerOptions {
  std::vector<std::string> authorized_keys = {};  // Z85 public keys admitted
  // Reads the authorized keys again; empty: they never change. A read that
  // fails (or finds none) keeps the keys read before, and says why.
  std::function<absl::StatusOr<std::vector<std::string>>()> reload = {};
  std::chrono::milliseconds reload_every{1000};
};

class ZapHandler {
 public:
  static constexpr std::chrono::seconds kLogEvery{10};

  // Binds the ZAP endpoint of `context` (one handler per context) and
  // starts answering.
  static absl::StatusOr<std::unique_ptr<ZapHandler>> Start(
      zmq::context_t& context, ZapHandlerOptions options);
  // Stops the thread and closes its sockets, so the context can terminate.
  ~ZapHandler();

  int64_t accepted() const { return accepted_; }
  // ZAP requests refused: an unknown client key or another mechanism.
  int64_t denied() const { return denied_; }
  // Handshakes that failed before ZAP: no CURVE, a wrong server key.
  int64_t failed_handshakes() const { return failed_handshakes_; }
  // Counts and logs one such failure, a ZMQ_EVENT_HANDSHAKE_FAILED_* event
  // with its value (for PROTOCOL, a ZMQ_PROTOCOL_ERROR_* code).
  void CountFailedHandshake(uint16_t event, uint32_t value);

 private:
  ZapHandler(zmq::socket_t handler, ZapHandlerOptions options);
  void Run();
  void Answer();
  // Rereads the keys if reload_ says how and reload_every_ has passed.
  void MaybeReload();
  // Logs `what` unless a denial was logged less than kLogEvery ago.
  void LogDenial(const std::string& what);

  zmq::socket_t handler_;  // REP at inproc://zeromq.zap.01
  const std::function<absl::StatusOr<std::vector<std::string>>()> reload_;
  const std::chrono::milliseconds reload_every_;
  // Only the handler's thread uses these three after Start.
  std::set<std::string> authorized_;  // Z85 public keys
  std::chrono::steady_clock::time_point last_reload_;
  std::string last_reload_error_;  // logged once until it changes
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> accepted_{0};
  std::atomic<int64_t> denied_{0};
  std::atomic<int64_t> failed_handshakes_{0};
  // Both the handler's thread and the socket's owner log.
  std::mutex log_mutex_;
  std::chrono::steady_clock::time_point last_log_{};
  int64_t unlogged_ = 0;  // refusals since the last line
  std::thread thread_;
};

}  // namespace ponder

#endif  // PONDER_TRANSPORT_ZAP_HANDLER_H_
