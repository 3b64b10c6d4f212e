// The modeled clock's charging rules and cost-profile validation.
#include "budget/cost_profile.h"

#include <fstream>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "mcts/mcts.h"
#include "net/evaluator.h"
#include "tests/testing/outside_loader.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

// A valid profile whose costs are easy to add up by hand.
constexpr char kProfile[] = R"({
  "name": "hand",
  "description": "round numbers for tests",
  "budget_check": "charge",
  "costs": {
    "default": {
      "trace_s": 1, "search_step_s": 10, "replay_path": true,
      "evaluation_s": 100, "real_step_s": 1000, "episode_s": 10000,
      "update_s": 2, "update_sample_s": 0.5, "training_call_s": 7,
      "flop_s": 0
    },
    "cartpole": {},
    "racecar": {"search_step_s": 20, "replay_path": false}
  },
  "sources": {"default.trace_s": "chosen", "racecar.search_step_s": "chosen"}
})";

CostProfile HandProfile() {
  absl::StatusOr<CostProfile> profile = CostProfile::Parse(kProfile, "test");
  EXPECT_TRUE(profile.ok()) << profile.status();
  return *profile;
}

ChargeRates HandRates(absl::string_view env, double forward_flops = 0.0) {
  absl::StatusOr<ChargeRates> rates =
      HandProfile().RatesFor(env, forward_flops, 8);
  EXPECT_TRUE(rates.ok()) << rates.status();
  return rates.value_or(ChargeRates());
}

TEST(ChargeRatesTest, ChargesEachCategoryAtItsRates) {
  const ChargeRates rates = HandRates("cartpole");
  OperationCounts counts;
  counts.traces = 3;
  counts.path_steps = 6;
  counts.model_steps = 3;
  counts.evaluations = 4;
  counts.real_steps = 2;
  counts.episodes = 1;
  counts.updates = 5;
  counts.update_samples = 80;
  counts.training_calls = 2;
  const CategorySeconds seconds = rates.Charge(counts);
  EXPECT_DOUBLE_EQ(seconds[TimeCategory::kPlan], 3 * 1 + 6 * 10 + 4 * 100);
  EXPECT_DOUBLE_EQ(seconds[TimeCategory::kAct], 2 * 1000 + 1 * 10000);
  EXPECT_DOUBLE_EQ(seconds[TimeCategory::kLearn], 5 * 2 + 80 * 0.5 + 2 * 7);
  EXPECT_DOUBLE_EQ(seconds[TimeCategory::kMessaging], 0.0);
  EXPECT_EQ(rates.Seconds(counts), seconds.Total());
}

TEST(ChargeRatesTest, EnvironmentSectionOverridesTheDefault) {
  const ChargeRates rates = HandRates("racecar");
  EXPECT_EQ(rates.search_step, 20.0);
  EXPECT_FALSE(rates.replay_path);
  EXPECT_EQ(rates.trace, 1.0);  // from the default
  OperationCounts counts;
  counts.path_steps = 6;
  counts.model_steps = 3;
  // Without replay, only the steps really simulated are charged.
  EXPECT_EQ(rates.ChargedSearchSteps(counts), 3);
}

// The default section fills in what an environment's section leaves out,
// but never prices an environment the profile has no section for: another
// environment's costs would be charged for it unseen.
TEST(ChargeRatesTest, AnEnvironmentWithoutASectionIsRefusedNamingBoth) {
  EXPECT_EQ(HandRates("cartpole").search_step, 10.0);  // its empty section
  for (const char* env : {"mountaincar", "python:my_env.py:MyEnv"}) {
    absl::StatusOr<ChargeRates> rates = HandProfile().RatesFor(env, 0.0, 8);
    EXPECT_EQ(rates.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(rates.status().message(),
                HasSubstr(absl::StrCat("cost profile hand does not price "
                                       "environment ",
                                       env, " (it prices cartpole, racecar)")));
    EXPECT_THAT(rates.status().message(),
                HasSubstr(absl::StrCat("ponder calibrate --env=", env)));
    EXPECT_EQ(HandProfile().CheckPrices(env), rates.status());
  }
}

// Environments from outside Ponder have no names to list: a section for
// one is known by its loader's prefix (envs/registry.h).
TEST(CostProfileTest, AnExternalEnvironmentsSectionIsKnownByItsLoader) {
  RegisterEnvironmentLoader(&kOutsideLoader);
  const auto with_section = [](absl::string_view env) {
    return CostProfile::Parse(
        absl::StrReplaceAll(kProfile, {{"\"cartpole\": {}",
                                        absl::StrCat("\"", env, "\": {}")}}),
        "t");
  };
  absl::StatusOr<CostProfile> outside = with_section("outside:my_env");
  ASSERT_TRUE(outside.ok()) << outside.status();
  EXPECT_TRUE(outside->CheckPrices("outside:my_env").ok());
  EXPECT_FALSE(outside->CheckPrices("outside:your_env").ok());
  EXPECT_THAT(with_section("elsewhere:my_env").status().message(),
              HasSubstr("costs.elsewhere:my_env: not an environment"));
}

TEST(ChargeRatesTest, FlopsAreChargedPerEvaluationAndThreeTimesPerSample) {
  std::string text =
      absl::StrReplaceAll(kProfile, {{"\"flop_s\": 0", "\"flop_s\": 0.001"}});
  absl::StatusOr<CostProfile> profile = CostProfile::Parse(text, "flops");
  ASSERT_TRUE(profile.ok()) << profile.status();
  const ChargeRates rates = *profile->RatesFor("cartpole", 1000.0, 8);
  EXPECT_DOUBLE_EQ(rates.evaluation, 100 + 1.0);
  EXPECT_DOUBLE_EQ(rates.update_sample, 0.5 + 3.0);
}

// A greedy search (c = 0) under uniform priors and zero values goes one
// level deeper on every trace: trace k ends at depth k. A replaying profile
// charges each trace its depth in search steps.
TEST(ChargeRatesTest, ATraceOfDepthDCostsDSearchStepsWhenReplaying) {
  auto model = MakeEnvironment({"cartpole", {}});
  ASSERT_TRUE(model.ok());
  UniformEvaluator evaluator((*model)->observation_size(),
                             (*model)->num_actions());
  Mcts search(MctsOptions(), model->get(), &evaluator, /*seed=*/3);
  (*model)->Reset(1);
  ASSERT_TRUE(search.StartEpisode((*model)->Save()).ok());
  ASSERT_TRUE(search.Search(3, /*c=*/0.0, [] { return false; }).ok());
  const OperationCounts& counts = search.counts();
  EXPECT_EQ(counts.traces, 3);
  EXPECT_EQ(counts.path_steps, 1 + 2 + 3);
  EXPECT_EQ(counts.model_steps, 3);
  EXPECT_EQ(counts.evaluations, 1 + 3);  // the root, then each new node
  const ChargeRates replaying = HandRates("cartpole");
  EXPECT_DOUBLE_EQ(replaying.Seconds(counts), 3 * 1 + 6 * 10 + 4 * 100);
  const ChargeRates stored = HandRates("racecar");
  EXPECT_DOUBLE_EQ(stored.Seconds(counts), 3 * 1 + 3 * 20 + 4 * 100);
}

// The hand profile with RaceCar's traces charged at the original's depths:
// at 4 traces a step (2 doublings) the depth ramps from 1 + 2 * 0.5 = 2 to
// 2 + 2 * 1 = 4 between the actor's 40th and 80th trace (ramp steps of 40
// and 80 at exponent 1: the same traces whatever the traces per step).
std::string DepthProfile() {
  return absl::StrReplaceAll(
      kProfile,
      {{"\"racecar\": {\"search_step_s\": 20, \"replay_path\": false}",
        R"("racecar": {"search_step_s": 20, "replay_depth_start": 1,
            "replay_depth_start_per_doubling": 0.5, "replay_depth_end": 2,
            "replay_depth_end_per_doubling": 1, "replay_depth_most": 5,
            "replay_depth_ramp_from_steps": 40,
            "replay_depth_ramp_to_steps": 80,
            "replay_depth_ramp_exponent": 1})"}});
}

ChargeRates DepthRates(int traces_per_step) {
  absl::StatusOr<CostProfile> profile =
      CostProfile::Parse(DepthProfile(), "depth");
  EXPECT_TRUE(profile.ok()) << profile.status();
  if (!profile.ok()) return ChargeRates();
  absl::StatusOr<ChargeRates> rates =
      profile->RatesFor("racecar", 0.0, traces_per_step);
  EXPECT_TRUE(rates.ok()) << rates.status();
  return rates.value_or(ChargeRates());
}

TEST(ReplayDepthTest, TheRunsTracesPerStepSetTheDepthsAndTheRamp) {
  const ChargeRates rates = DepthRates(4);
  ASSERT_TRUE(rates.replay_depth.has_value());
  EXPECT_DOUBLE_EQ(rates.replay_depth->start, 2.0);
  EXPECT_DOUBLE_EQ(rates.replay_depth->end, 4.0);
  EXPECT_DOUBLE_EQ(rates.replay_depth->ramp_from, 40.0);
  EXPECT_DOUBLE_EQ(rates.replay_depth->ramp_to, 80.0);
  // 64 traces a step would ramp to 2 + 6, beyond the most of 5; one trace
  // a step starts at the depth at one.
  EXPECT_DOUBLE_EQ(DepthRates(64).replay_depth->start, 4.0);
  EXPECT_DOUBLE_EQ(DepthRates(64).replay_depth->end, 5.0);
  EXPECT_DOUBLE_EQ(DepthRates(1).replay_depth->start, 1.0);
  // Sections without the keys charge the path as before.
  EXPECT_FALSE(HandRates("cartpole").replay_depth.has_value());
}

TEST(ReplayDepthTest, StepsAreTheDepthSummedOverTheTraces) {
  const ReplayDepth depth = *DepthRates(4).replay_depth;
  EXPECT_DOUBLE_EQ(depth.StepsOf(0), 0.0);
  EXPECT_DOUBLE_EQ(depth.StepsOf(40), 2.0 * 40);
  // Halfway up the ramp: 2 a trace plus the triangle its rise adds.
  EXPECT_DOUBLE_EQ(depth.StepsOf(60), 2.0 * 60 + 2.0 * 20 * 20 / (2 * 40));
  EXPECT_DOUBLE_EQ(depth.StepsOf(80), 2.0 * 80 + 2.0 * 40 / 2);
  EXPECT_DOUBLE_EQ(depth.StepsOf(100), 200.0 + 4.0 * 20);
  double before = 0.0;
  for (int64_t traces = 1; traces <= 120; ++traces) {
    const double added = depth.StepsOf(traces) - before;
    EXPECT_GE(added, 2.0 - 1e-12) << traces;
    EXPECT_LE(added, 4.0 + 1e-12) << traces;
    before = depth.StepsOf(traces);
  }
  // A ramp of no width is a step up.
  const ReplayDepth step{.start = 1, .end = 3, .ramp_from = 10, .ramp_to = 10};
  EXPECT_DOUBLE_EQ(step.StepsOf(10), 10.0);
  EXPECT_DOUBLE_EQ(step.StepsOf(12), 10.0 + 3.0 * 2);
}

// Under the original's depths a trace costs what its index in the actor's
// run says: the path an actor claims to have walked is not charged, so no
// claim inflates the charge beyond the traces the learner bounds
// (learner/claim_checks.h), at most replay_depth_most steps each.
TEST(ReplayDepthTest, ChargesTheTracesNotTheClaimedPath) {
  const ChargeRates rates = DepthRates(4);
  OperationCounts counts;
  counts.traces = 100;
  counts.path_steps = 100;
  counts.model_steps = 100;
  const double charged = rates.Seconds(counts);
  EXPECT_DOUBLE_EQ(charged, 100 * 1 + 280.0 * 20);
  counts.path_steps = 100000;
  counts.model_steps = 0;
  EXPECT_EQ(rates.Seconds(counts), charged);
  counts.traces = 1000000;
  EXPECT_LE(rates.ChargedSearchSteps(counts), 5.0 * counts.traces);
}

// Each broken profile is refused with an error naming what is wrong.
struct BrokenProfile {
  const char* what;
  std::string from;
  std::string to;
  const char* error;
};

class CostProfileValidationTest
    : public ::testing::TestWithParam<BrokenProfile> {};

TEST_P(CostProfileValidationTest, NamesTheProblem) {
  const BrokenProfile& broken = GetParam();
  const std::string text =
      absl::StrReplaceAll(kProfile, {{broken.from, broken.to}});
  ASSERT_NE(text, kProfile) << "the substitution did not apply";
  absl::StatusOr<CostProfile> profile = CostProfile::Parse(text, "broken.json");
  ASSERT_FALSE(profile.ok()) << broken.what;
  EXPECT_THAT(profile.status().message(), HasSubstr("broken.json"));
  EXPECT_THAT(profile.status().message(), HasSubstr(broken.error));
}

INSTANTIATE_TEST_SUITE_P(
    Broken, CostProfileValidationTest,
    ::testing::Values(
        BrokenProfile{"missing cost", "\"update_s\": 2, ", "",
                      "costs.default.update_s is missing"},
        BrokenProfile{"negative cost", "\"trace_s\": 1", "\"trace_s\": -1",
                      "costs.default.trace_s must be a number of seconds >= 0"},
        BrokenProfile{"unknown cost key", "\"flop_s\": 0",
                      "\"flop_s\": 0, \"gpu_s\": 1",
                      "unknown key 'costs.default.gpu_s'"},
        BrokenProfile{"unknown top-level key", "\"name\": \"hand\"",
                      "\"name\": \"hand\", \"nmae\": 1", "unknown key 'nmae'"},
        BrokenProfile{"unknown environment", "\"racecar\": {",
                      "\"racecars\": {", "costs.racecars: not an environment"},
        BrokenProfile{"bad check", "\"charge\"", "\"sometimes\"",
                      "budget_check must be charge or episode"},
        BrokenProfile{"source of nothing", "\"default.trace_s\"",
                      "\"default.trace\"",
                      "sources.default.trace names no cost"},
        BrokenProfile{"flag not a bool", "\"replay_path\": true",
                      "\"replay_path\": 1",
                      "replay_path must be true or false"},
        BrokenProfile{"no description", "\"round numbers for tests\"", "\"\"",
                      "'description' must be a non-empty string"},
        BrokenProfile{"not JSON", "\"costs\": {", "\"costs\": {{",
                      "cost profile broken.json"}));

class ReplayDepthValidationTest
    : public ::testing::TestWithParam<BrokenProfile> {};

TEST_P(ReplayDepthValidationTest, NamesTheProblem) {
  const BrokenProfile& broken = GetParam();
  const std::string text =
      absl::StrReplaceAll(DepthProfile(), {{broken.from, broken.to}});
  ASSERT_NE(text, DepthProfile()) << "the substitution did not apply";
  absl::StatusOr<CostProfile> profile = CostProfile::Parse(text, "broken.json");
  ASSERT_FALSE(profile.ok()) << broken.what;
  EXPECT_THAT(profile.status().message(), HasSubstr(broken.error));
}

INSTANTIATE_TEST_SUITE_P(
    Broken, ReplayDepthValidationTest,
    ::testing::Values(
        BrokenProfile{"some keys only", "\"replay_depth_most\": 5,", "",
                      "costs.racecar gives some replay_depth_* keys but not "
                      "replay_depth_most (all of them or none)"},
        BrokenProfile{"most below one step", "\"replay_depth_most\": 5",
                      "\"replay_depth_most\": 0.5",
                      "costs.racecar.replay_depth_most must be >= 1"},
        BrokenProfile{"ramp ends before it starts",
                      "\"replay_depth_ramp_to_steps\": 80",
                      "\"replay_depth_ramp_to_steps\": 30",
                      "replay_depth_ramp_from_steps must not exceed "
                      "replay_depth_ramp_to_steps"},
        BrokenProfile{"negative ramp", "\"replay_depth_ramp_from_steps\": 40",
                      "\"replay_depth_ramp_from_steps\": -40",
                      "costs.racecar.replay_depth_ramp_from_steps must be a "
                      "number >= 0"},
        BrokenProfile{"not a number", "\"replay_depth_end\": 2",
                      "\"replay_depth_end\": \"deep\"",
                      "costs.racecar.replay_depth_end must be a finite "
                      "number"},
        BrokenProfile{"no replayed path",
                      "\"search_step_s\": 20, \"replay_depth",
                      "\"search_step_s\": 20, \"replay_path\": false, "
                      "\"replay_depth",
                      "costs.racecar.replay_depth_* need replay_path true"}));

TEST(ReplayDepthTest, InterceptsAndRisesMayBeNegative) {
  const std::string text = absl::StrReplaceAll(
      DepthProfile(),
      {{"\"replay_depth_end\": 2", "\"replay_depth_end\": -2"}});
  absl::StatusOr<CostProfile> profile = CostProfile::Parse(text, "signed");
  ASSERT_TRUE(profile.ok()) << profile.status();
  // -2 + 2 * 1 at 4 traces a step: clamped to the one step a trace takes.
  EXPECT_DOUBLE_EQ(profile->RatesFor("racecar", 0.0, 4)->replay_depth->end,
                   1.0);
}

TEST(ReplayDepthTest, Paper2019ChargesRaceCarAtTheOriginalsDepthsOnly) {
  absl::StatusOr<CostProfile> profile = CostProfile::Load("paper2019");
  ASSERT_TRUE(profile.ok()) << profile.status();
  for (const std::string& env : EnvironmentNames()) {
    absl::StatusOr<ChargeRates> rates = profile->RatesFor(env, 1.35e5, 16);
    ASSERT_TRUE(rates.ok()) << rates.status();
    EXPECT_EQ(rates->replay_depth.has_value(), env == "racecar") << env;
  }
}

TEST(CostProfileTest, AFileIsReadAndAMissingOneIsNamed) {
  const std::string path = absl::StrCat(::testing::TempDir(), "/hand.json");
  std::ofstream(path) << kProfile;
  absl::StatusOr<CostProfile> profile = CostProfile::Load(path);
  ASSERT_TRUE(profile.ok()) << profile.status();
  EXPECT_EQ(profile->name(), "hand");
  absl::StatusOr<CostProfile> missing = CostProfile::Load("/nonexistent.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.status().message(),
              HasSubstr("--cost_profile=/nonexistent.json is neither a "
                        "built-in profile"));
}

TEST(CostProfileTest, EveryBuiltinProfileLoadsForEveryEnvironment) {
  EXPECT_THAT(CostProfile::BuiltinNames(),
              ::testing::IsSupersetOf({"paper2019", "native", "flops"}));
  for (const std::string& name : CostProfile::BuiltinNames()) {
    absl::StatusOr<CostProfile> profile = CostProfile::Load(name);
    ASSERT_TRUE(profile.ok()) << name << ": " << profile.status();
    EXPECT_EQ(profile->name(), name);
    for (const std::string& env : EnvironmentNames()) {
      absl::StatusOr<ChargeRates> priced =
          profile->RatesFor(env, 1.35e5, /*traces_per_step=*/16);
      ASSERT_TRUE(priced.ok()) << priced.status();
      const ChargeRates& rates = *priced;
      EXPECT_GT(rates.evaluation + rates.search_step + rates.trace, 0.0)
          << name << " charges nothing for planning in " << env;
      EXPECT_GT(rates.update + rates.update_sample, 0.0) << name;
    }
  }
}

}  // namespace
}  // namespace ponder
