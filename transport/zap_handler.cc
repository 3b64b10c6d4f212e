#include "transport/zap_handler.h"

#include <pthread.h>
#include <zmq.h>

#include <cerrno>
#include <csignal>
#include <iterator>
#include <zmq_addon.hpp>

#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "transport/handshake_monitor.h"

namespace ponder {
namespace {

// Only the learner serves CURVE.
constexpr char kWho[] = "learner";
constexpr char kZapEndpoint[] = "inproc://zeromq.zap.01";
constexpr long kPollMs = 100;  // how soon the thread notices a stop

const char* Refused(const HandshakeFailure& failure) {
  if (failure.mechanism_mismatch()) return "a peer without CURVE keys";
  if (failure.cryptographic()) {
    return "a peer holding the wrong learner public key";
  }
  return "a peer that broke the CURVE handshake";
}

}  // namespace

absl::StatusOr<std::unique_ptr<ZapHandler>> ZapHandler::Start(
    zmq::context_t& context, const std::vector<std::string>& authorized_keys,
    zmq::socket_t* watched) {
  zmq::socket_t handler(context, zmq::socket_type::rep);
  handler.set(zmq::sockopt::linger, 0);
  try {
    handler.bind(kZapEndpoint);
  } catch (const zmq::error_t& error) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot start the CURVE authenticator (", error.what(),
                     "): another one is running in this process"));
  }
  zmq::socket_t monitor;
  if (watched != nullptr) {
    absl::StatusOr<zmq::socket_t> events = MonitorHandshakes(context, watched);
    if (!events.ok()) return events.status();
    monitor = *std::move(events);
  }
  std::unique_ptr<ZapHandler> zap(new ZapHandler(
      std::move(handler), std::move(monitor),
      std::set<std::string>(authorized_keys.begin(), authorized_keys.end())));
  zap->thread_ = std::thread([raw = zap.get()] { raw->Run(); });
  return zap;
}

ZapHandler::ZapHandler(zmq::socket_t handler, zmq::socket_t monitor,
                       std::set<std::string> authorized)
    : handler_(std::move(handler)),
      monitor_(std::move(monitor)),
      authorized_(std::move(authorized)) {}

ZapHandler::~ZapHandler() {
  stop_ = true;
  thread_.join();
  // Closing alone frees the endpoint later, on libzmq's reaper thread; an
  // unbind frees it now, so that a new learner in this process can bind it.
  try {
    handler_.unbind(kZapEndpoint);
  } catch (const zmq::error_t&) {
    // Already gone with the context: nothing to free.
  }
  const int64_t denied = denied_;
  const int64_t failed = failed_handshakes_;
  if (denied + failed > 0) {
    Log(kWho, absl::StrCat("refused ", denied + failed,
                           " connection(s) in all: ", denied,
                           " denied by --authorized_keys, ", failed,
                           " failed CURVE handshake(s)"));
  }
}

void ZapHandler::Run() {
  // Signals (SIGTERM) belong to the main thread, whose waits they cut short.
  sigset_t all;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, nullptr);
  std::vector<zmq::pollitem_t> items = {{handler_.handle(), 0, ZMQ_POLLIN, 0}};
  if (monitor_) items.push_back({monitor_.handle(), 0, ZMQ_POLLIN, 0});
  while (!stop_) {
    try {
      zmq::poll(items.data(), items.size(), std::chrono::milliseconds(kPollMs));
      if (items[0].revents & ZMQ_POLLIN) Answer();
      if (items.size() > 1 && (items[1].revents & ZMQ_POLLIN)) {
        CountFailedHandshake();
      }
    } catch (const zmq::error_t& error) {
      if (error.num() == EINTR) continue;
      // Unanswered requests leave clients waiting: nobody gets in.
      Log(kWho, absl::StrCat("CURVE authenticator stopped: ", error.what()));
      return;
    }
  }
}

void ZapHandler::Answer() {
  std::vector<zmq::message_t> request;
  if (!zmq::recv_multipart(handler_, std::back_inserter(request),
                           zmq::recv_flags::dontwait)) {
    return;
  }
  auto frame = [&](size_t i) {
    return i < request.size() ? request[i].to_string() : std::string();
  };
  // RFC 27: version, request id, domain, address, identity, mechanism,
  // credentials (for CURVE, the client's 32-byte public key).
  std::string status = "200";
  std::string text = "OK";
  std::string user;
  if (request.size() < 6 || frame(0) != "1.0") {
    status = "500";
    text = "malformed ZAP request";
  } else if (frame(5) != "CURVE" || request.size() != 7 ||
             request[6].size() != 32) {
    status = "400";
    text = "CURVE keys required";
  } else {
    char key[41];
    zmq_z85_encode(key, static_cast<const uint8_t*>(request[6].data()), 32);
    if (authorized_.count(key) > 0) {
      user = key;
    } else {
      status = "400";
      text = absl::StrCat("public key ", key, " is not in --authorized_keys");
    }
  }
  if (status == "200") {
    ++accepted_;
  } else {
    ++denied_;
    LogDenial(absl::StrCat("a peer at ", frame(3), ": ", text));
  }
  const std::string request_id = frame(1);
  const zmq::const_buffer reply[] = {
      zmq::str_buffer("1.0"), zmq::buffer(request_id), zmq::buffer(status),
      zmq::buffer(text),      zmq::buffer(user),       zmq::str_buffer("")};
  zmq::send_multipart(handler_, reply);
}

void ZapHandler::CountFailedHandshake() {
  const std::optional<HandshakeFailure> failure =
      ReadHandshakeFailure(monitor_);
  // ZAP's own refusals are counted where they are made.
  if (!failure || failure->event == ZMQ_EVENT_HANDSHAKE_FAILED_AUTH) return;
  ++failed_handshakes_;
  LogDenial(Refused(*failure));
}

void ZapHandler::LogDenial(const std::string& what) {
  const auto now = std::chrono::steady_clock::now();
  ++unlogged_;
  const bool logged_before =
      last_log_ != std::chrono::steady_clock::time_point{};
  if (logged_before && now - last_log_ < kLogEvery) return;
  Log(kWho, absl::StrCat("refused ", what,
                         unlogged_ > 1 ? absl::StrCat(" and ", unlogged_ - 1,
                                                      " more since the last "
                                                      "such line")
                                       : "",
                         " (", denied_.load() + failed_handshakes_.load(),
                         " refused so far)"));
  last_log_ = now;
  unlogged_ = 0;
}

}  // namespace ponder
