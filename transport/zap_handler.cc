#include "transport/zap_handler.h"

#include <pthread.h>
#include <zmq.h>

#include <cerrno>
#include <csignal>
#include <iterator>
#include <zmq_addon.hpp>

#include "absl/strings/str_cat.h"
#include "common/log.h"

namespace ponder {
namespace {

// Only the learner serves CURVE.
constexpr char kWho[] = "learner";
constexpr char kZapEndpoint[] = "inproc://zeromq.zap.01";
constexpr long kPollMs = 100;  // how soon the thread notices a stop

const char* Refused(uint16_t event, uint32_t value) {
  if (event != ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL) {
    return "a peer whose CURVE handshake failed";
  }
  switch (value) {
    case ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH:
      return "a peer without CURVE keys";
    case ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC:
    case ZMQ_PROTOCOL_ERROR_ZMTP_KEY_EXCHANGE:
      return "a peer holding the wrong learner public key";
    default:
      return "a peer that broke the CURVE handshake";
  }
}

}  // namespace

absl::StatusOr<std::unique_ptr<ZapHandler>> ZapHandler::Start(
    zmq::context_t& context, ZapHandlerOptions options) {
  zmq::socket_t handler(context, zmq::socket_type::rep);
  handler.set(zmq::sockopt::linger, 0);
  try {
    handler.bind(kZapEndpoint);
  } catch (const zmq::error_t& error) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot start the CURVE authenticator (", error.what(),
                     "): another one is running in this process"));
  }
  std::unique_ptr<ZapHandler> zap(
      new ZapHandler(std::move(handler), std::move(options)));
  zap->thread_ = std::thread([raw = zap.get()] { raw->Run(); });
  return zap;
}

ZapHandler::ZapHandler(zmq::socket_t handler, ZapHandlerOptions options)
    : handler_(std::move(handler)),
      reload_(std::move(options.reload)),
      reload_every_(options.reload_every),
      authorized_(options.authorized_keys.begin(),
                  options.authorized_keys.end()),
      last_reload_(std::chrono::steady_clock::now()) {}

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
  zmq::pollitem_t item = {handler_.handle(), 0, ZMQ_POLLIN, 0};
  while (!stop_) {
    try {
      zmq::poll(&item, 1, std::chrono::milliseconds(kPollMs));
      if (item.revents & ZMQ_POLLIN) Answer();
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
    MaybeReload();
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

void ZapHandler::MaybeReload() {
  const auto now = std::chrono::steady_clock::now();
  if (!reload_ || now - last_reload_ < reload_every_) return;
  last_reload_ = now;
  absl::StatusOr<std::vector<std::string>> keys = reload_();
  if (!keys.ok()) {
    const std::string error(keys.status().message());
    if (error != last_reload_error_) {
      Log(kWho, absl::StrCat("cannot reread --authorized_keys (", error,
                             "); still admitting the ", authorized_.size(),
                             " key(s) read before"));
      last_reload_error_ = error;
    }
    return;
  }
  last_reload_error_.clear();
  std::set<std::string> now_authorized(keys->begin(), keys->end());
  if (now_authorized == authorized_) return;
  int added = 0;
  for (const std::string& key : now_authorized)
    added += !authorized_.count(key);
  const int removed =
      static_cast<int>(authorized_.size() + added - now_authorized.size());
  Log(kWho,
      absl::StrCat("--authorized_keys changed: ", added, " key(s) added, ",
                   removed, " removed; ", now_authorized.size(),
                   " admitted from now on (connections already "
                   "admitted stay)"));
  authorized_ = std::move(now_authorized);
}

void ZapHandler::CountFailedHandshake(uint16_t event, uint32_t value) {
  ++failed_handshakes_;
  LogDenial(Refused(event, value));
}

void ZapHandler::LogDenial(const std::string& what) {
  std::lock_guard<std::mutex> lock(log_mutex_);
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
