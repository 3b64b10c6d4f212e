#include "learner/actor_roster.h"

#include "gtest/gtest.h"
#include "transport/convert.h"

namespace ponder {
namespace {

proto::Hello HelloFor(const ExperimentConfig& config) {
  proto::Hello hello;
  hello.set_actor_name("someone");
  hello.set_settings_hash(config.SettingsHash());
  ToProto(config.AgreedSettings(), hello.mutable_settings());
  return hello;
}

ExperimentConfig TwoActors() {
  ExperimentConfig config;
  config.actors = 2;
  return config;
}

TEST(ActorRosterTest, AdmitsAgreeingActorsInOrderAndKnowsThemAgain) {
  const ExperimentConfig config = TwoActors();
  ActorRoster roster(config);
  ActorRoster::Admission first = roster.Admit("peer-a", HelloFor(config), 0);
  ASSERT_NE(first.actor, nullptr);
  EXPECT_TRUE(first.is_new);
  EXPECT_EQ(first.actor->name, "actor-0");
  ActorRoster::Admission second = roster.Admit("peer-b", HelloFor(config), 0);
  EXPECT_EQ(second.actor->index, 1);
  ActorRoster::Admission again = roster.Admit("peer-a", HelloFor(config), 0);
  EXPECT_FALSE(again.is_new);
  EXPECT_EQ(again.actor, first.actor);
  EXPECT_EQ(roster.size(), 2);
  EXPECT_EQ(roster.Find("peer-c"), nullptr);
}

TEST(ActorRosterTest, RefusesOtherSettingsNamingOnlyTheSetting) {
  ExperimentConfig config;
  config.c_start = 0.25;
  ActorRoster roster(config);
  ExperimentConfig other = config;
  other.c_start = 0.5;
  ActorRoster::Admission refused = roster.Admit("peer-a", HelloFor(other), 0);
  EXPECT_EQ(refused.actor, nullptr);
  ASSERT_TRUE(refused.refusal.has_value());
  EXPECT_EQ(refused.refusal->setting(), "c_start");
  EXPECT_EQ(refused.refusal->reason().find("0.25"), std::string::npos)
      << refused.refusal->reason();
  EXPECT_EQ(roster.size(), 0);
}

TEST(ActorRosterTest, RefusesNewcomersOnceEverySlotIsHeld) {
  const ExperimentConfig config = TwoActors();
  ActorRoster roster(config);
  roster.Admit("peer-a", HelloFor(config), 0);
  roster.Admit("peer-b", HelloFor(config), 0);
  for (int i = 0; i < 100; ++i) {
    ActorRoster::Admission refused =
        roster.Admit(absl::StrCat("stranger-", i), HelloFor(config), 0);
    ASSERT_EQ(refused.actor, nullptr);
    ASSERT_TRUE(refused.refusal.has_value());
  }
  EXPECT_EQ(roster.size(), 2);
}

TEST(ActorRosterTest, WeightsGoOneAtATimeAndOnlyWhenNewer) {
  ExperimentConfig config;
  ActorRoster roster(config);
  ActorEntry* actor = roster.Admit("peer-a", HelloFor(config), 0).actor;
  EXPECT_EQ(roster.ready(), 0);
  EXPECT_TRUE(roster.TakeWeightsTurn(actor, 0));
  EXPECT_FALSE(roster.TakeWeightsTurn(actor, 1));  // version 0 in flight
  // Repeated Hellos change nothing about what is in flight.
  roster.Admit("peer-a", HelloFor(config), 0);
  EXPECT_FALSE(roster.TakeWeightsTurn(actor, 1));
  roster.AcknowledgeWeights(actor, 0);
  EXPECT_EQ(roster.ready(), 1);
  EXPECT_FALSE(roster.TakeWeightsTurn(actor, 0));  // holds it already
  EXPECT_TRUE(roster.TakeWeightsTurn(actor, 1));
  roster.AcknowledgeWeights(actor, 1);
  roster.FinalReport(actor, /*run_goes_on=*/false);
  EXPECT_FALSE(roster.TakeWeightsTurn(actor, 2));  // it has left
  EXPECT_TRUE(roster.AllFinal());
  EXPECT_EQ(roster.departures(), 0);
}

TEST(ActorRosterTest, ASilentProcessDepartsAndComesBackIfNotReplaced) {
  const ExperimentConfig config = TwoActors();
  ActorRoster roster(config);
  ActorEntry* a = roster.Admit("peer-a", HelloFor(config), 0).actor;
  ActorEntry* b = roster.Admit("peer-b", HelloFor(config), 0).actor;
  roster.Heard(b, 9.0);
  std::vector<ActorEntry*> departed = roster.DepartSilent(10.5, 10.0);
  ASSERT_EQ(departed.size(), 1u);
  EXPECT_EQ(departed[0], a);
  EXPECT_TRUE(a->departed);
  EXPECT_EQ(roster.ready(), 0);
  EXPECT_FALSE(roster.AllFinal());  // b is still expected
  roster.Heard(a, 11.0);            // only slow
  EXPECT_FALSE(a->departed);
  EXPECT_EQ(roster.departures(), 0);
}

TEST(ActorRosterTest, AReplacementTakesADepartedSlotAndCarriesItsSpending) {
  ExperimentConfig config;
  ActorRoster roster(config);
  ActorEntry* slot = roster.Admit("peer-a", HelloFor(config), 0).actor;
  slot->batch_counts.traces = 100;
  slot->counts.traces = 130;  // a report after the newest batch
  slot->ledger.cpu[TimeCategory::kPlan] = 4.0;
  slot->resume_point.set_next_episode(3);
  roster.AcknowledgeWeights(slot, 2);
  roster.FinalReport(slot, /*run_goes_on=*/true);
  EXPECT_TRUE(slot->departed);
  EXPECT_EQ(roster.departures(), 1);

  ActorRoster::Admission replacement =
      roster.Admit("peer-b", HelloFor(config), 5.0);
  ASSERT_EQ(replacement.actor, slot);
  EXPECT_TRUE(replacement.replacement);
  EXPECT_EQ(slot->processes, 2);
  EXPECT_FALSE(slot->departed);
  EXPECT_FALSE(slot->acked_version.has_value());
  EXPECT_EQ(slot->resume_point.next_episode(), 3);
  // It continues from the newest batch; the departed process's later work
  // stays charged.
  EXPECT_EQ(slot->counts.traces, 100);
  EXPECT_EQ(slot->TotalCounts().traces, 130);
  EXPECT_DOUBLE_EQ(slot->TotalLedger().cpu.Total(), 4.0);
  EXPECT_EQ(roster.Find("peer-a"), nullptr);
  EXPECT_EQ(roster.Find("peer-b"), slot);
}

TEST(ActorRosterTest, RestoredSlotsAwaitProcessesThatContinueThem) {
  ExperimentConfig config = TwoActors();
  ActorRoster before(config);
  ActorEntry* a = before.Admit("peer-a", HelloFor(config), 0).actor;
  before.Admit("peer-b", HelloFor(config), 0);
  a->resume_point.set_next_episode(7);
  a->resume_point.mutable_counts()->set_real_steps(70);
  a->ledger.wall[TimeCategory::kPlan] = 2.0;
  google::protobuf::RepeatedPtrField<proto::SlotState> saved;
  before.SaveTo(&saved);

  ActorRoster after(config);
  ASSERT_TRUE(after.Restore(saved, /*departures=*/0).ok());
  EXPECT_EQ(after.size(), 2);
  EXPECT_EQ(after.ready(), 0);
  ActorRoster::Admission first = after.Admit("peer-c", HelloFor(config), 0);
  ASSERT_NE(first.actor, nullptr);
  EXPECT_EQ(first.actor->index, 0);
  EXPECT_EQ(first.actor->resume_point.next_episode(), 7);
  EXPECT_EQ(first.actor->counts.real_steps, 70);
  EXPECT_DOUBLE_EQ(first.actor->TotalLedger().wall.Total(), 2.0);

  ExperimentConfig one;
  ActorRoster too_small(one);
  EXPECT_FALSE(too_small.Restore(saved, 0).ok());
}

}  // namespace
}  // namespace ponder
