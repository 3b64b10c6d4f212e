// The actors a learner knows, by routing id: who was admitted (and why the
// others were refused), which weights each holds or has in flight, and what
// each last reported.
//
//   ActorRoster roster(config);
//   ActorRoster::Admission admission = roster.Admit(peer, hello);
//   if (admission.refusal.has_value()) { /* send it */ }
//   if (roster.TakeWeightsTurn(admission.actor, version)) { /* send */ }
//
// The learner sends an actor the next weights only after it acknowledged
// the previous ones, and always the newest (proto/ponder.proto).
#ifndef PONDER_LEARNER_ACTOR_ROSTER_H_
#define PONDER_LEARNER_ACTOR_ROSTER_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/experiment_config.h"
#include "common/operation_counts.h"
#include "common/time_ledger.h"
#include "proto/ponder.pb.h"

namespace ponder {

struct ActorEntry {
  int index = 0;
  std::string name;  // actor-<index>
  std::optional<uint64_t> acked_version;
  bool weights_in_flight = false;
  uint64_t last_sequence = 0;  // of the newest SampleBatch taken
  LedgerTotals ledger;
  OperationCounts counts;    // as of the newest batch or report
  int64_t bad_messages = 0;  // as the actor reported them
  bool final_report = false;
};

class ActorRoster {
 public:
  explicit ActorRoster(const ExperimentConfig& config);

  struct Admission {
    ActorEntry* actor = nullptr;  // null when refused
    std::optional<proto::Refusal> refusal;
    bool is_new = false;  // false for a repeated Hello
  };
  // A known peer keeps its entry; a new one is admitted when its settings
  // agree with the learner's, else refused naming the first that differs.
  Admission Admit(const std::string& peer, const proto::Hello& hello);

  // Null for a peer that has not been admitted.
  ActorEntry* Find(const std::string& peer);

  // Whether `actor` should be sent weights `version` now; if so it counts as
  // in flight until AcknowledgeWeights. A repeated Hello calls
  // ResendWeights first, since the first answer may have been lost.
  bool TakeWeightsTurn(ActorEntry* actor, uint64_t version);
  void AcknowledgeWeights(ActorEntry* actor, uint64_t version);
  void ResendWeights(ActorEntry* actor) { actor->weights_in_flight = false; }

  // Actors holding some weights (the budget waits for config.actors).
  int ready() const;
  bool AllFinal() const;
  int size() const { return static_cast<int>(actors_.size()); }
  int64_t reported_bad_messages() const;
  // Routing ids and entries, for broadcasts.
  const std::map<std::string, ActorEntry>& by_peer() const { return actors_; }
  // Entries by index, for reports.
  std::vector<const ActorEntry*> ByIndex() const;

 private:
  std::vector<Setting> settings_;
  uint64_t settings_hash_;
  std::map<std::string, ActorEntry> actors_;
};

}  // namespace ponder

#endif  // PONDER_LEARNER_ACTOR_ROSTER_H_
