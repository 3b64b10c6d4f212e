// The actor slots of a run and the processes holding them: who was admitted
// (and why the others were refused), which weights each holds or has in
// flight, what each last reported, and who departed.
//
//   ActorRoster roster(config);
//   ActorRoster::Admission admission = roster.Admit(peer, hello);
//   if (admission.refusal.has_value()) { /* send it */ }
//   if (roster.TakeWeightsTurn(admission.actor, version)) { /* send */ }
//
// A run has config.actors slots. A slot whose process departed (it sent its
// final report while the run went on, or fell silent) is given to the next
// newcomer, which continues the slot's play (ActorEntry::resume_point); the
// slot keeps what its earlier processes spent (`carried`), so the budget and
// budget.json count every process. The learner sends a process the next
// weights only after it acknowledged the previous ones, and always the
// newest (proto/ponder.proto), whatever it says in between.
#ifndef PONDER_LEARNER_ACTOR_ROSTER_H_
#define PONDER_LEARNER_ACTOR_ROSTER_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "budget/operation_counts.h"
#include "budget/time_ledger.h"
#include "proto/ponder.pb.h"
#include "proto/resume_point.pb.h"
#include "settings/experiment_config.h"

namespace ponder {

// One slot and the process holding it now.
struct ActorEntry {
  int index = 0;
  std::string name;   // actor-<index>
  std::string peer;   // routing id of the process holding the slot
  int processes = 1;  // how many processes have held the slot
  // The holding process left (final report) or fell silent; the slot waits
  // for a replacement.
  bool departed = false;
  double last_heard_s = 0.0;  // learner wall clock
  std::optional<uint64_t> acked_version;
  bool weights_in_flight = false;
  uint64_t last_sequence = 0;  // of the newest SampleBatch taken
  LedgerTotals ledger;         // the holding process's, since Start
  LedgerTotals carried;        // the slot's earlier processes', summed
  // As of the newest batch or report; a replacement continues from the
  // newest batch's.
  OperationCounts counts;
  OperationCounts batch_counts;  // as of the newest batch
  // What departed processes did after their last batch.
  OperationCounts carried_counts;
  int64_t bad_messages = 0;          // as the holding process reported them
  int64_t carried_bad_messages = 0;  // its earlier processes'
  bool final_report = false;
  // Where the slot's play continues; empty before its first batch.
  proto::PlayerResume resume_point;

  // Wall and CPU seconds, and operations, of every process that held the
  // slot.
  LedgerTotals TotalLedger() const;
  OperationCounts TotalCounts() const;
};

class ActorRoster {
 public:
  explicit ActorRoster(const ExperimentConfig& config);

  struct Admission {
    ActorEntry* actor = nullptr;  // null when refused
    std::optional<proto::Refusal> refusal;
    bool is_new = false;       // false for a repeated Hello
    bool replacement = false;  // took a departed process's slot
  };
  // A holding peer keeps its slot (a repeated Hello). A new one is refused
  // when its settings differ (naming the first setting that differs, never
  // the learner's value) or when every slot is held; otherwise it gets a
  // free slot, else a departed one.
  Admission Admit(const std::string& peer, const proto::Hello& hello,
                  double now_s);

  // The slot held by `peer`; null for anyone else.
  ActorEntry* Find(const std::string& peer);
  const ActorEntry* Find(const std::string& peer) const;

  // Marks heard-from; a departed slot's process that speaks again (it was
  // only slow) gets its slot back while nobody replaced it.
  void Heard(ActorEntry* actor, double now_s);
  // The holding processes silent for more than `timeout_s`, now departed.
  std::vector<ActorEntry*> DepartSilent(double now_s, double timeout_s);
  // The holding process's connection dropped: departed, unless it had
  // already left; returns whether it departed now.
  bool Depart(ActorEntry* actor);
  // The holding process sent its final report.
  void FinalReport(ActorEntry* actor, bool run_goes_on);

  // Whether `actor` should be sent weights `version` now; if so it counts as
  // in flight until AcknowledgeWeights.
  bool TakeWeightsTurn(ActorEntry* actor, uint64_t version);
  void AcknowledgeWeights(ActorEntry* actor, uint64_t version);

  // Slots whose process holds some weights (the budget waits for
  // config.actors).
  int ready() const;
  // Whether no slot's process is still expected to report.
  bool AllFinal() const;
  int size() const { return static_cast<int>(slots_.size()); }
  int64_t departures() const { return departures_; }
  // Hellos refused by this process (settings that differ, every slot held).
  int64_t refused_hellos() const { return refused_hellos_; }
  int64_t reported_bad_messages() const;
  // Slots by index, for broadcasts and reports; departed ones included.
  const std::vector<ActorEntry>& slots() const { return slots_; }

  // For a resume point: each slot as of its newest batch, with what its
  // processes spent. Restored slots await new processes, which continue
  // their play as replacements do.
  void SaveTo(
      google::protobuf::RepeatedPtrField<proto::SlotState>* slots) const;
  absl::Status Restore(
      const google::protobuf::RepeatedPtrField<proto::SlotState>& slots,
      int64_t departures);

 private:
  int capacity_;
  std::vector<Setting> settings_;
  uint64_t settings_hash_;
  std::vector<ActorEntry> slots_;
  std::map<std::string, int> slot_by_peer_;
  int64_t departures_ = 0;
  int64_t refused_hellos_ = 0;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_ACTOR_ROSTER_H_
