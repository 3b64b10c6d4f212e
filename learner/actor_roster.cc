#include "learner/actor_roster.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "transport/convert.h"
#include "transport/protocol_names.h"

namespace ponder {
LedgerTotals ActorEntry::TotalLedger() const {
  LedgerTotals total = carried;
  total.wall += ledger.wall;
  total.cpu += ledger.cpu;
  return total;
}

OperationCounts ActorEntry::TotalCounts() const {
  OperationCounts total = carried_counts;
  total += counts;
  return total;
}

ActorRoster::ActorRoster(const ExperimentConfig& config)
    : capacity_(config.actors),
      settings_(config.AgreedSettings()),
      settings_hash_(config.SettingsHash()) {
  // Admit hands out pointers into the slots: they must never move.
  slots_.reserve(static_cast<size_t>(capacity_));
}

ActorRoster::Admission ActorRoster::Admit(const std::string& peer,
                                          const proto::Hello& hello,
                                          double now_s) {
  Admission admission;
  if (ActorEntry* known = Find(peer); known != nullptr) {
    admission.actor = known;
    return admission;
  }
  proto::Refusal refusal;
  if (hello.settings_hash() != settings_hash_) {
    const std::optional<SettingDifference> diff =
        FirstDifference(settings_, FromProto(hello.settings()));
    refusal.set_setting(diff.has_value() ? diff->name : "settings_hash");
    // The learner's value stays private: a refusal must not let a stranger
    // learn the run's settings one Hello at a time.
    refusal.set_reason(diff.has_value()
                           ? absl::StrCat("setting ", diff->name,
                                          " differs from the learner's (the "
                                          "actor has '",
                                          diff->theirs, "')")
                           : "the settings hash differs");
    admission.refusal = std::move(refusal);
    ++refused_hellos_;
    return admission;
  }
  ActorEntry* slot = nullptr;
  if (size() < capacity_) {
    slot = &slots_.emplace_back();
    slot->index = size() - 1;
    slot->name = absl::StrCat("actor-", slot->index);
  } else {
    auto departed =
        std::find_if(slots_.begin(), slots_.end(),
                     [](const ActorEntry& s) { return s.departed; });
    if (departed == slots_.end()) {
      // An actor that replaces a dead one may come before the death is
      // noticed: it tries again (actor/learner_link.h).
      refusal.set_setting(kSlotsTakenSetting);
      refusal.set_reason(absl::StrCat("the run has all its ", capacity_,
                                      " actor(s); none has departed"));
      admission.refusal = std::move(refusal);
      ++refused_hellos_;
      return admission;
    }
    slot = &*departed;
    slot_by_peer_.erase(slot->peer);
    // The slot keeps what its earlier processes spent and where its play
    // stands; everything about the conversation starts again.
    slot->carried = slot->TotalLedger();
    // The replacement continues from the newest batch (its Welcome says so);
    // what the departed process did after it stays charged.
    slot->carried_counts = slot->TotalCounts();
    slot->carried_counts -= slot->batch_counts;
    slot->counts = slot->batch_counts;
    slot->carried_bad_messages += slot->bad_messages;
    slot->ledger = LedgerTotals();
    slot->bad_messages = 0;
    slot->acked_version.reset();
    slot->weights_in_flight = false;
    slot->last_sequence = 0;
    slot->final_report = false;
    slot->departed = false;
    ++slot->processes;
    admission.replacement = true;
  }
  slot->peer = peer;
  slot->last_heard_s = now_s;
  slot_by_peer_[peer] = slot->index;
  admission.actor = slot;
  admission.is_new = true;
  return admission;
}

ActorEntry* ActorRoster::Find(const std::string& peer) {
  return const_cast<ActorEntry*>(std::as_const(*this).Find(peer));
}

const ActorEntry* ActorRoster::Find(const std::string& peer) const {
  auto known = slot_by_peer_.find(peer);
  return known == slot_by_peer_.end() ? nullptr : &slots_[known->second];
}

void ActorRoster::Heard(ActorEntry* actor, double now_s) {
  actor->last_heard_s = now_s;
  if (actor->departed && !actor->final_report) {
    actor->departed = false;
    --departures_;
  }
}

std::vector<ActorEntry*> ActorRoster::DepartSilent(double now_s,
                                                   double timeout_s) {
  std::vector<ActorEntry*> departed;
  for (ActorEntry& slot : slots_) {
    if (now_s - slot.last_heard_s > timeout_s && Depart(&slot)) {
      departed.push_back(&slot);
    }
  }
  return departed;
}

bool ActorRoster::Depart(ActorEntry* actor) {
  if (actor->departed || actor->final_report) return false;
  actor->departed = true;
  ++departures_;
  return true;
}

void ActorRoster::FinalReport(ActorEntry* actor, bool run_goes_on) {
  if (actor->final_report) return;
  actor->final_report = true;
  if (run_goes_on && !actor->departed) {
    actor->departed = true;
    ++departures_;
  }
}

bool ActorRoster::TakeWeightsTurn(ActorEntry* actor, uint64_t version) {
  if (actor->weights_in_flight || actor->final_report || actor->departed) {
    return false;
  }
  if (actor->acked_version.has_value() && *actor->acked_version >= version) {
    return false;
  }
  actor->weights_in_flight = true;
  return true;
}

void ActorRoster::AcknowledgeWeights(ActorEntry* actor, uint64_t version) {
  actor->weights_in_flight = false;
  if (!actor->acked_version.has_value() || version > *actor->acked_version) {
    actor->acked_version = version;
  }
}

int ActorRoster::ready() const {
  return static_cast<int>(
      std::count_if(slots_.begin(), slots_.end(), [](const ActorEntry& s) {
        return s.acked_version.has_value() && !s.departed;
      }));
}

bool ActorRoster::AllFinal() const {
  return std::all_of(slots_.begin(), slots_.end(), [](const ActorEntry& s) {
    return s.final_report || s.departed;
  });
}

int64_t ActorRoster::reported_bad_messages() const {
  int64_t bad = 0;
  for (const ActorEntry& slot : slots_) {
    bad += slot.carried_bad_messages + slot.bad_messages;
  }
  return bad;
}

void ActorRoster::SaveTo(
    google::protobuf::RepeatedPtrField<proto::SlotState>* slots) const {
  for (const ActorEntry& slot : slots_) {
    proto::SlotState* state = slots->Add();
    state->set_index(slot.index);
    state->set_processes(slot.processes);
    *state->mutable_resume_point() = slot.resume_point;
    // What the holding process did after its newest batch is redone from
    // the resume point; earlier processes' excess stays charged.
    ToProto(slot.carried_counts, state->mutable_carried_counts());
    const LedgerTotals spent = slot.TotalLedger();
    ToProto(spent.wall, state->mutable_carried_wall());
    ToProto(spent.cpu, state->mutable_carried_cpu());
    state->set_bad_messages(slot.carried_bad_messages + slot.bad_messages);
  }
}

absl::Status ActorRoster::Restore(
    const google::protobuf::RepeatedPtrField<proto::SlotState>& slots,
    int64_t departures) {
  if (slots.size() > capacity_) {
    return absl::InvalidArgumentError(
        absl::StrCat("the resume point has ", slots.size(),
                     " actor slots, the run ", capacity_));
  }
  slots_.clear();
  slot_by_peer_.clear();
  for (const proto::SlotState& state : slots) {
    if (state.index() != size()) {
      return absl::InvalidArgumentError(
          "the resume point's actor slots are out of order");
    }
    ActorEntry& slot = slots_.emplace_back();
    slot.index = state.index();
    slot.name = absl::StrCat("actor-", slot.index);
    slot.processes = state.processes();
    slot.departed = true;
    slot.resume_point = state.resume_point();
    slot.counts = FromProto(state.resume_point().counts());
    slot.batch_counts = slot.counts;
    slot.carried_counts = FromProto(state.carried_counts());
    slot.carried.wall = FromProto(state.carried_wall());
    slot.carried.cpu = FromProto(state.carried_cpu());
    slot.carried_bad_messages = state.bad_messages();
  }
  departures_ = departures;
  return absl::OkStatus();
}

}  // namespace ponder
