// What a learner session is set with (LearnerOptions) and what it works with
// (LearnerParts), apart from the session so that the session's parts
// (learner/learner_session.h) and its reports can name them.
//
//   LearnerParts parts;
//   parts.clock = RealClock::Get();
//   parts.socket = socket.get();  // bound at options.bind
#ifndef PONDER_LEARNER_LEARNER_PARTS_H_
#define PONDER_LEARNER_LEARNER_PARTS_H_

#include <optional>
#include <string>

#include "budget/budget_meter.h"
#include "common/clock.h"
#include "learner/training_schedule.h"
#include "metrics/metrics_server.h"
#include "rundir/run_writer.h"
#include "transport/socket.h"
#include "transport/wire_shape.h"

namespace ponder {

// The process name on the learner's log lines (common/log.h).
inline constexpr char kLearnerLog[] = "learner";

struct LearnerOptions {
  std::string bind;     // required, e.g. "tcp://127.0.0.1:5555"
  std::string out_dir;  // required: the run directory
  // Continue the run in out_dir from its resume point if it holds one
  // (else start it); without, a directory holding a run is refused.
  bool resume = false;
  // CURVE keys for the socket bound at `bind`, or none.
  SocketSecurity security;
  double progress_every_s = 0.5;
  // After Stop, how long actors get to send their final ledgers.
  double stop_grace_s = 3.0;
  // Largest number of async updates between two looks at the inbox.
  int updates_per_poll = 8;
  // Silence after which an actor counts as departed (its slot then goes to
  // the next newcomer). Live actors report at least every second.
  double actor_timeout_s = 10.0;
  // Where the run's Prometheus metrics are served ("HOST:PORT", or a port
  // on loopback); empty: nowhere.
  std::string metrics_bind;
};

// What a session works with; the pointers must outlive it.
struct LearnerParts {
  Clock* clock = nullptr;
  Socket* socket = nullptr;  // a bound ROUTER
  RunWriter* writer = nullptr;
  TrainingSchedule* training = nullptr;
  WireShape shape;
  // Modeled budgets: what the run charges at.
  std::optional<Prices> prices;
  // Whether the socket admits only authenticated peers (CURVE): then any
  // peer's Ping learns the run's state, not only an admitted actor's.
  bool peers_authenticated = false;
  // Where each progress.json's moment is published as metrics; none
  // without --metrics_bind.
  PublishedMetrics* metrics = nullptr;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_LEARNER_PARTS_H_
