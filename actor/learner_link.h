// An actor's side of the conversation with its learner (the flow is described
// once, in proto/ponder.proto): the handshake, the inbox, the budget the
// learner announces and the batches in flight.
//
//   LearnerLink link(options, config, shape, socket.get(), clock, &ledger);
//   PONDER_RETURN_IF_ERROR(link.Handshake(interrupted));
//   while (!link.started()) PONDER_RETURN_IF_ERROR(link.Pump(0.05));
//   PONDER_RETURN_IF_ERROR(link.SendBatch(std::move(batch), modeled_seconds));
//
// The socket and the clock are passed in, so tests drive a link over an
// inproc socket with a simulated clock. The link only records what the
// learner said; the actor decides what to do with it. Once welcomed, it
// stamps the learner's run id on everything it sends and ignores messages
// of any other run.
#ifndef PONDER_ACTOR_LEARNER_LINK_H_
#define PONDER_ACTOR_LEARNER_LINK_H_

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "budget/budget_meter.h"
#include "budget/operation_counts.h"
#include "budget/time_ledger.h"
#include "common/clock.h"
#include "common/rate_limited_log.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"
#include "transport/socket.h"
#include "transport/wire_shape.h"

namespace ponder {

struct LearnerLinkOptions {
  std::string connect;               // for messages only
  double connect_timeout_s = 120.0;  // waiting for a learner to answer
  // Silence of a still-connected learner that counts as a lost one. Long,
  // because a sync learner says nothing during its training pass, which a
  // big buffer on a slow machine (or a sanitizer build) makes minutes long;
  // a dead learner drops the connection and is noticed in learner_lost_s.
  double learner_timeout_s = 300.0;
  // How long a dropped connection may stay without word from this run's
  // learner: a learner that died (or was replaced by another run's) is
  // noticed in this time, a busy one only after learner_timeout_s.
  double learner_lost_s = 3.0;
  double hello_every_s = 1.0;  // Hellos until a learner answers
  double ping_after_s = 1.0;   // silence after which the actor pings
};

class LearnerLink {
 public:
  // The pointers must outlive the link.
  LearnerLink(const LearnerLinkOptions& options, const ExperimentConfig& config,
              const WireShape& shape, Socket* socket, Clock* clock,
              TimeLedger* ledger);

  // Says Hello until a Welcome (OK) or a Refusal (FailedPrecondition naming
  // the setting) arrives, connect_timeout_s passes or `interrupted()`. A
  // refusal for want of a free slot is not final: the Hellos go on.
  absl::Status Handshake(const std::string& actor_name,
                         absl::FunctionRef<bool()> interrupted);

  // Handles every message that arrives within `timeout_s` (the first wait
  // may block; the rest are drained). Pings a quiet learner and fails once
  // it has been silent for learner_timeout_s, or learner_lost_s after the
  // connection dropped. `in_search` charges nothing to the ledger: the
  // search accounts for its own messaging.
  absl::Status Pump(double timeout_s, bool in_search = false);

  // Newest weights received and not yet taken, if any.
  std::optional<proto::Weights> TakeNewestWeights();
  absl::Status AcknowledgeWeights(uint64_t version, bool in_search = false);
  // Sends a batch; `modeled_seconds` is this actor's modeled charge at the
  // batch's end, against which the learner's SampleAck states what is left.
  absl::Status SendBatch(const proto::Envelope& batch, double modeled_seconds);
  // `departing` (with `final`): the actor leaves before the run's end.
  absl::Status SendLedger(const OperationCounts& counts, bool final,
                          bool in_search = false, bool departing = false);

  const proto::Welcome& welcome() const { return *welcome_; }
  bool started() const { return started_; }
  // Set by Stop; the learner's reason.
  bool stopped() const { return stop_.has_value(); }
  const std::string& stop_reason() const { return *stop_; }
  // The budget as the learner's Start announced it, and this actor's share
  // of it as the learner's SampleAcks update it; before Start, a share that
  // is never spent.
  const BudgetMeter& budget() const { return *budget_; }
  // Sync: the weights version the actor must hold before playing on.
  uint64_t required_version() const { return required_version_; }
  int unacked_batches() const { return static_cast<int>(unacked_.size()); }
  int64_t bad_messages() const { return bad_messages_; }

 private:
  absl::Status Handle(const RawMessage& raw);
  void OnStart(const proto::Start& start);
  absl::Status Send(const proto::Envelope& envelope, bool in_search);

  LearnerLinkOptions options_;
  const ExperimentConfig& config_;
  const WireShape& shape_;
  Socket* socket_;
  Clock* clock_;
  TimeLedger* ledger_;
  std::string who_ = "actor";

  std::optional<proto::Welcome> welcome_;
  std::optional<proto::Weights> newest_weights_;
  bool started_ = false;
  std::optional<std::string> stop_;
  std::unique_ptr<BudgetMeter> budget_;
  uint64_t required_version_ = 0;
  // Unacknowledged batches -> this actor's modeled seconds when sent.
  std::map<uint64_t, double> unacked_;
  int64_t bad_messages_ = 0;
  RateLimitedLog bad_message_log_{clock_};
  double last_heard_ = 0.0;
  double last_ping_ = 0.0;
  std::optional<double> lost_since_;  // the connection dropped at
  bool told_other_run_ = false;
  bool told_slots_taken_ = false;
};

}  // namespace ponder

#endif  // PONDER_ACTOR_LEARNER_LINK_H_
