#include "actor/learner_link.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "transport/convert.h"
#include "transport/protocol_names.h"
#include "transport/validation.h"

namespace ponder {

LearnerLink::LearnerLink(const LearnerLinkOptions& options,
                         const ExperimentConfig& config, const WireShape& shape,
                         Socket* socket, Clock* clock, TimeLedger* ledger)
    : options_(options),
      config_(config),
      shape_(shape),
      socket_(socket),
      clock_(clock),
      ledger_(ledger),
      budget_(BudgetMeter::Make(config.budget_kind, config.budget_seconds,
                                clock)) {}

absl::Status LearnerLink::Send(const proto::Envelope& envelope,
                               bool in_search) {
  std::optional<LedgerScope> scope;
  if (!in_search) scope.emplace(ledger_, TimeCategory::kMessaging);
  return socket_->Send(envelope);
}

absl::Status LearnerLink::Handshake(const std::string& actor_name,
                                    absl::FunctionRef<bool()> interrupted) {
  who_ = absl::StrCat("actor ", actor_name);
  const proto::Envelope hello = MakeEnvelope([&](proto::Envelope* e) {
    proto::Hello* h = e->mutable_hello();
    h->set_actor_name(actor_name);
    h->set_settings_hash(config_.SettingsHash());
    ToProto(config_.AgreedSettings(), h->mutable_settings());
  });
  Log(who_, absl::StrCat("connecting to ", options_.connect));
  const double give_up = clock_->WallSeconds() + options_.connect_timeout_s;
  double next_hello = clock_->WallSeconds();
  while (!welcome_.has_value()) {
    const double now = clock_->WallSeconds();
    if (now > give_up) {
      return absl::DeadlineExceededError(absl::StrCat(
          "no learner answered at --connect=", options_.connect, " within ",
          options_.connect_timeout_s, " s (--connect_timeout)"));
    }
    if (interrupted()) return absl::CancelledError("interrupted");
    if (now >= next_hello) {
      // Hellos queue while the learner is absent; the learner answers a
      // repeated Hello from the same actor with the same Welcome.
      PONDER_RETURN_IF_ERROR(Send(hello, /*in_search=*/false));
      next_hello = now + options_.hello_every_s;
    }
    last_heard_ = now;  // no silence check before the Welcome
    PONDER_RETURN_IF_ERROR(Pump(0.1));
  }
  who_ = absl::StrCat("actor-", welcome_->actor_index());
  Log(who_, absl::StrCat("welcomed, schedule ",
                         ScheduleName(FromProto(welcome_->schedule()))));
  return absl::OkStatus();
}

absl::Status LearnerLink::Pump(double timeout_s, bool in_search) {
  double wait = timeout_s;
  while (true) {
    absl::StatusOr<std::optional<RawMessage>> message;
    {
      std::optional<LedgerScope> scope;
      if (!in_search) {
        scope.emplace(ledger_, wait > 0.0 ? TimeCategory::kWaiting
                                          : TimeCategory::kMessaging);
      }
      message = socket_->Receive(wait);
    }
    PONDER_RETURN_IF_ERROR(message.status());
    if (!message->has_value()) break;
    std::optional<LedgerScope> scope;
    if (!in_search) scope.emplace(ledger_, TimeCategory::kMessaging);
    PONDER_RETURN_IF_ERROR(Handle(**message));
    wait = 0.0;
  }
  const double now = clock_->WallSeconds();
  if (socket_->TakeDisconnected() && welcome_.has_value() &&
      !lost_since_.has_value()) {
    lost_since_ = now;
  }
  if (lost_since_.has_value() && now - *lost_since_ > options_.learner_lost_s) {
    return absl::UnavailableError(
        absl::StrCat("the connection to the learner at ", options_.connect,
                     " dropped and its run has not spoken for ",
                     options_.learner_lost_s, " s: the learner is gone"));
  }
  if (now - last_heard_ > options_.learner_timeout_s) {
    return absl::UnavailableError(absl::StrCat(
        "the learner at ", options_.connect, " has been silent for ",
        options_.learner_timeout_s, " s"));
  }
  if (now - last_heard_ > options_.ping_after_s &&
      now - last_ping_ > options_.ping_after_s) {
    last_ping_ = now;
    PONDER_RETURN_IF_ERROR(Send(MakeEnvelope([](proto::Envelope* e) {
                                  e->mutable_ping()->set_nonce(1);
                                }),
                                in_search));
  }
  return absl::OkStatus();
}

absl::Status LearnerLink::Handle(const RawMessage& raw) {
  absl::StatusOr<proto::Envelope> envelope =
      raw.well_formed ? DecodeEnvelope(raw.payload, shape_, Receiver::kActor)
                      : absl::InvalidArgumentError("message of several frames");
  if (!envelope.ok()) {
    ++bad_messages_;
    bad_message_log_.Record(who_, absl::StrCat("dropped a bad message: ",
                                               envelope.status().message()));
    return absl::OkStatus();
  }
  if (welcome_.has_value() && envelope->run_id() != welcome_->run_id()) {
    // Another learner on the same endpoint: not ours to listen to.
    if (!told_other_run_) {
      told_other_run_ = true;
      Log(who_, "ignoring messages of another run (did the learner restart?)");
    }
    return absl::OkStatus();
  }
  last_heard_ = clock_->WallSeconds();
  lost_since_.reset();
  switch (envelope->body_case()) {
    case proto::Envelope::kWelcome:
      if (!welcome_.has_value()) {
        welcome_ = envelope->welcome();
        socket_->StampRunId(welcome_->run_id());
      }
      break;
    case proto::Envelope::kRefusal:
      if (!welcome_.has_value() &&
          envelope->refusal().setting() == kSlotsTakenSetting) {
        // The actor it replaces may not be known dead yet: the Hellos go on
        // until connect_timeout_s.
        if (!told_slots_taken_) {
          told_slots_taken_ = true;
          Log(who_, absl::StrCat("waiting for a free slot: ",
                                 envelope->refusal().reason()));
        }
        break;
      }
      return absl::FailedPreconditionError(absl::StrCat(
          "the learner refused this actor: ", envelope->refusal().reason()));
    case proto::Envelope::kWeights:
      if (!newest_weights_.has_value() ||
          envelope->weights().version() > newest_weights_->version()) {
        newest_weights_ = std::move(*envelope->mutable_weights());
      }
      break;
    case proto::Envelope::kSampleAck: {
      const proto::SampleAck& ack = envelope->sample_ack();
      auto sent = unacked_.find(ack.sequence());
      if (sent != unacked_.end()) {
        // The learner's figure counts this actor as of that batch.
        budget_->UpdateShare(sent->second, ack.remaining_seconds());
        unacked_.erase(sent);
      }
      required_version_ = std::max(required_version_, ack.weights_version());
      break;
    }
    case proto::Envelope::kStart:
      if (!started_) OnStart(envelope->start());
      break;
    case proto::Envelope::kStop:
      if (!stop_.has_value()) stop_ = envelope->stop().reason();
      break;
    default:  // Pong: hearing from the learner is all it says.
      break;
  }
  return absl::OkStatus();
}

void LearnerLink::OnStart(const proto::Start& start) {
  started_ = true;
  ledger_->Restart();
  // The learner's kind rules, whatever this actor's settings say.
  Prices prices;
  prices.rates = FromProto(start.rates());
  budget_ = BudgetMeter::Make(FromProto(start.budget_kind()),
                              config_.budget_seconds, clock_, prices);
  budget_->StartShare(start.remaining_seconds(),
                      welcome_->has_resume()
                          ? FromProto(welcome_->resume().counts())
                          : OperationCounts());
  Log(who_,
      absl::StrCat("budget started, ", start.remaining_seconds(),
                   " s remaining (", BudgetKindName(budget_->kind()), ")"));
}

std::optional<proto::Weights> LearnerLink::TakeNewestWeights() {
  std::optional<proto::Weights> weights = std::move(newest_weights_);
  newest_weights_.reset();
  return weights;
}

absl::Status LearnerLink::AcknowledgeWeights(uint64_t version, bool in_search) {
  return Send(MakeEnvelope([&](proto::Envelope* e) {
                e->mutable_weights_ack()->set_version(version);
              }),
              in_search);
}

absl::Status LearnerLink::SendBatch(const proto::Envelope& batch,
                                    double modeled_seconds) {
  unacked_[batch.sample_batch().sequence()] = modeled_seconds;
  return Send(batch, /*in_search=*/false);
}

absl::Status LearnerLink::SendLedger(const OperationCounts& counts, bool final,
                                     bool in_search, bool departing) {
  const LedgerTotals totals = ledger_->Totals();
  return Send(MakeEnvelope([&](proto::Envelope* e) {
                proto::LedgerReport* report = e->mutable_ledger_report();
                ToProto(totals.wall, report->mutable_wall());
                ToProto(totals.cpu, report->mutable_cpu());
                ToProto(counts, report->mutable_counts());
                report->set_final(final);
                report->set_departing(final && departing);
                report->set_bad_messages(bad_messages_);
              }),
              in_search);
}

}  // namespace ponder
