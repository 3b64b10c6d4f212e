#include "transport/connection_guard.h"

#include <pthread.h>
#include <sys/socket.h>
#include <zmq.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/clock.h"
#include "common/rate_limited_log.h"

namespace ponder {
namespace {

constexpr char kWho[] = "learner";
constexpr long kPollMs = 100;  // how soon the thread notices a stop

}  // namespace

std::optional<MonitorEvent> ReadMonitorEvent(zmq::socket_t& monitor) {
  // Two frames: the event number and its value, then the endpoint.
  zmq::message_t frame;
  if (!monitor.recv(frame, zmq::recv_flags::dontwait)) return std::nullopt;
  MonitorEvent event;
  if (frame.size() >= sizeof(event.event) + sizeof(event.value)) {
    std::memcpy(&event.event, frame.data(), sizeof(event.event));
    std::memcpy(&event.value, frame.data<char>() + sizeof(event.event),
                sizeof(event.value));
  }
  while (monitor.get(zmq::sockopt::rcvmore)) {
    if (!monitor.recv(frame, zmq::recv_flags::dontwait)) break;
  }
  return event;
}

int ConnectionGuard::FirstRefused(int open_file_limit) {
  return std::max(open_file_limit - std::max(128, open_file_limit / 8), 1);
}

std::unique_ptr<ConnectionGuard> ConnectionGuard::Start(zmq::socket_t monitor,
                                                        int first_refused) {
  std::unique_ptr<ConnectionGuard> guard(
      new ConnectionGuard(std::move(monitor), first_refused));
  guard->thread_ = std::thread([raw = guard.get()] { raw->Run(); });
  return guard;
}

ConnectionGuard::ConnectionGuard(zmq::socket_t monitor, int first_refused)
    : monitor_(std::move(monitor)), first_refused_(first_refused) {}

ConnectionGuard::~ConnectionGuard() {
  stop_ = true;
  thread_.join();
}

std::vector<MonitorEvent> ConnectionGuard::TakeEvents() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(events_, {});
}

void ConnectionGuard::Run() {
  // Signals (SIGTERM) belong to the main thread, whose waits they cut short.
  sigset_t all;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, nullptr);
  RateLimitedLog cut_log(RealClock::Get());
  zmq::pollitem_t item = {monitor_.handle(), 0, ZMQ_POLLIN, 0};
  while (!stop_) {
    try {
      zmq::poll(&item, 1, std::chrono::milliseconds(kPollMs));
      if ((item.revents & ZMQ_POLLIN) == 0) continue;
      while (std::optional<MonitorEvent> event = ReadMonitorEvent(monitor_)) {
        if (event->event != ZMQ_EVENT_ACCEPTED) {
          std::lock_guard<std::mutex> lock(mutex_);
          events_.push_back(*event);
          continue;
        }
        const int descriptor = static_cast<int>(event->value);
        if (descriptor < first_refused_) continue;
        // ZeroMQ reads the end of the stream and closes the connection.
        ::shutdown(descriptor, SHUT_RDWR);
        cut_log.Record(
            kWho, absl::StrCat("cut a connection (", ++cut_,
                               " so far): descriptors from ", first_refused_,
                               " on are kept for the learner's own files"));
      }
    } catch (const zmq::error_t& error) {
      if (error.num() == EINTR) continue;
      return;  // the context is ending
    }
  }
}

}  // namespace ponder
