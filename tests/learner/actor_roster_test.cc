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

TEST(ActorRosterTest, AdmitsAgreeingActorsInOrderAndKnowsThemAgain) {
  ExperimentConfig config;
  ActorRoster roster(config);
  ActorRoster::Admission first = roster.Admit("peer-a", HelloFor(config));
  ASSERT_NE(first.actor, nullptr);
  EXPECT_TRUE(first.is_new);
  EXPECT_EQ(first.actor->name, "actor-0");
  ActorRoster::Admission second = roster.Admit("peer-b", HelloFor(config));
  EXPECT_EQ(second.actor->index, 1);
  ActorRoster::Admission again = roster.Admit("peer-a", HelloFor(config));
  EXPECT_FALSE(again.is_new);
  EXPECT_EQ(again.actor, first.actor);
  EXPECT_EQ(roster.size(), 2);
  EXPECT_EQ(roster.Find("peer-c"), nullptr);
}

TEST(ActorRosterTest, RefusesOtherSettingsNamingTheFirstDifference) {
  ExperimentConfig config;
  ActorRoster roster(config);
  ExperimentConfig other = config;
  other.c_start = 0.5;
  ActorRoster::Admission refused = roster.Admit("peer-a", HelloFor(other));
  EXPECT_EQ(refused.actor, nullptr);
  ASSERT_TRUE(refused.refusal.has_value());
  EXPECT_EQ(refused.refusal->setting(), "c_start");
  EXPECT_EQ(roster.size(), 0);
}

TEST(ActorRosterTest, WeightsGoOneAtATimeAndOnlyWhenNewer) {
  ExperimentConfig config;
  ActorRoster roster(config);
  ActorEntry* actor = roster.Admit("peer-a", HelloFor(config)).actor;
  EXPECT_EQ(roster.ready(), 0);
  EXPECT_TRUE(roster.TakeWeightsTurn(actor, 0));
  EXPECT_FALSE(roster.TakeWeightsTurn(actor, 1));  // version 0 in flight
  roster.AcknowledgeWeights(actor, 0);
  EXPECT_EQ(roster.ready(), 1);
  EXPECT_FALSE(roster.TakeWeightsTurn(actor, 0));  // holds it already
  EXPECT_TRUE(roster.TakeWeightsTurn(actor, 1));
  roster.ResendWeights(actor);  // a repeated Hello: the answer may be lost
  EXPECT_TRUE(roster.TakeWeightsTurn(actor, 1));
  actor->final_report = true;
  roster.AcknowledgeWeights(actor, 1);
  EXPECT_FALSE(roster.TakeWeightsTurn(actor, 2));  // it has left
  EXPECT_TRUE(roster.AllFinal());
}

}  // namespace
}  // namespace ponder
