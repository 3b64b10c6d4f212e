// A learner's ROUTER socket's monitor, read on a thread of its own, which
// keeps connections from taking the descriptors the learner needs for its
// own files: ZeroMQ accepts every TCP connection it can (ZMQ_MAX_SOCKETS
// does not limit one socket's connections) and an idle one needs no Hello,
// key or handshake, so 1,100 of them under a 1,024 open-file limit left the
// learner unable to write progress.json.
//
// Descriptors are handed out lowest first, so a connection accepted on
// descriptor D means D descriptors below it are in use: the guard cuts
// (shutdown(2), after which ZeroMQ closes it) every connection accepted on a
// descriptor at or above `first_refused`, at once, and logs it (rate
// limited). The open-file limit less a reserve is what no connection may
// take. The other events it keeps for the socket's owner.
//
//   std::unique_ptr<ConnectionGuard> guard = ConnectionGuard::Start(
//       std::move(monitor), ConnectionGuard::FirstRefused(OpenFileLimit()));
//   for (const MonitorEvent& event : guard->TakeEvents()) { ... }
#ifndef PONDER_TRANSPORT_CONNECTION_GUARD_H_
#define PONDER_TRANSPORT_CONNECTION_GUARD_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>
#include <zmq.hpp>

namespace ponder {

// One event of a socket monitor (zmq_socket_monitor): the event number and
// its value (a descriptor for a connection's events, an error code for a
// failed handshake).
struct MonitorEvent {
  uint16_t event = 0;
  uint32_t value = 0;
};

// The next event `monitor` holds, waiting for none; nullopt if none.
std::optional<MonitorEvent> ReadMonitorEvent(zmq::socket_t& monitor);

class ConnectionGuard {
 public:
  // The lowest descriptor a connection may not have under an open-file
  // limit of `open_file_limit`: an eighth of the limit, and at least 128,
  // stays for the learner's files.
  static int FirstRefused(int open_file_limit);

  // Takes over `monitor` (a PAIR connected to the socket's monitor,
  // receiving at least ZMQ_EVENT_ACCEPTED).
  static std::unique_ptr<ConnectionGuard> Start(zmq::socket_t monitor,
                                                int first_refused);
  // Stops the thread and closes the monitor.
  ~ConnectionGuard();

  // The events other than accepts since the last call, oldest first.
  std::vector<MonitorEvent> TakeEvents();
  // Connections cut so far.
  int64_t cut() const { return cut_; }

 private:
  ConnectionGuard(zmq::socket_t monitor, int first_refused);
  void Run();

  zmq::socket_t monitor_;  // only the thread uses it after Start
  const int first_refused_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> cut_{0};
  std::mutex mutex_;
  std::vector<MonitorEvent> events_;  // under mutex_
  std::thread thread_;
};

}  // namespace ponder

#endif  // PONDER_TRANSPORT_CONNECTION_GUARD_H_
