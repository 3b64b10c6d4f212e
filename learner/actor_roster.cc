#include "learner/actor_roster.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "transport/convert.h"

namespace ponder {

ActorRoster::ActorRoster(const ExperimentConfig& config)
    : settings_(config.AgreedSettings()),
      settings_hash_(config.SettingsHash()) {}

ActorRoster::Admission ActorRoster::Admit(const std::string& peer,
                                          const proto::Hello& hello) {
  Admission admission;
  if (auto known = actors_.find(peer); known != actors_.end()) {
    admission.actor = &known->second;
    return admission;
  }
  if (hello.settings_hash() != settings_hash_) {
    const std::optional<SettingDifference> diff =
        FirstDifference(settings_, FromProto(hello.settings()));
    proto::Refusal refusal;
    refusal.set_setting(diff.has_value() ? diff->name : "settings_hash");
    refusal.set_reason(diff.has_value()
                           ? absl::StrCat("setting ", diff->name,
                                          " differs: the learner has '",
                                          diff->mine, "', the actor has '",
                                          diff->theirs, "'")
                           : "the settings hash differs");
    admission.refusal = std::move(refusal);
    return admission;
  }
  ActorEntry actor;
  actor.index = size();
  actor.name = absl::StrCat("actor-", actor.index);
  admission.actor = &actors_.emplace(peer, std::move(actor)).first->second;
  admission.is_new = true;
  return admission;
}

ActorEntry* ActorRoster::Find(const std::string& peer) {
  auto known = actors_.find(peer);
  return known == actors_.end() ? nullptr : &known->second;
}

bool ActorRoster::TakeWeightsTurn(ActorEntry* actor, uint64_t version) {
  if (actor->weights_in_flight || actor->final_report) return false;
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
  int ready = 0;
  for (const auto& [peer, actor] : actors_) {
    ready += actor.acked_version.has_value() ? 1 : 0;
  }
  return ready;
}

bool ActorRoster::AllFinal() const {
  return std::all_of(actors_.begin(), actors_.end(), [](const auto& entry) {
    return entry.second.final_report;
  });
}

int64_t ActorRoster::reported_bad_messages() const {
  int64_t bad = 0;
  for (const auto& [peer, actor] : actors_) bad += actor.bad_messages;
  return bad;
}

std::vector<const ActorEntry*> ActorRoster::ByIndex() const {
  std::vector<const ActorEntry*> ordered;
  for (const auto& [peer, actor] : actors_) ordered.push_back(&actor);
  std::sort(ordered.begin(), ordered.end(),
            [](const ActorEntry* a, const ActorEntry* b) {
              return a->index < b->index;
            });
  return ordered;
}

}  // namespace ponder
