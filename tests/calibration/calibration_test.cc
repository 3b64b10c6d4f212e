// The calibration runs this build's real search and training; what it
// writes must be a cost profile the modeled clock accepts.
#include "calibration/calibration.h"

#include <string>

#include "budget/cost_profile.h"
#include "envs/registry.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(CalibrationTest, WritesANativeProfileForEveryEnvironment) {
  CalibrationOptions options;
  options.batch_seconds = 1e-3;  // the numbers are noise; their form is not
  options.batches = 1;
  options.n_mcts = 2;
  absl::StatusOr<Json> json = CalibrateNativeProfile(options);
  ASSERT_TRUE(json.ok()) << json.status();
  absl::StatusOr<CostProfile> profile =
      CostProfile::Parse(DumpJson(*json), "calibrated");
  ASSERT_TRUE(profile.ok()) << profile.status();
  EXPECT_EQ(profile->name(), "native");
  EXPECT_EQ(profile->budget_check(), BudgetCheck::kEveryCharge);
  for (const std::string& env : EnvironmentNames()) {
    EXPECT_TRUE(json->at("costs").contains(env)) << env;
    absl::StatusOr<ChargeRates> priced =
        profile->RatesFor(env, 1.0e5, /*traces_per_step=*/8);
    ASSERT_TRUE(priced.ok()) << priced.status();
    const ChargeRates& rates = *priced;
    EXPECT_GT(rates.evaluation, 0.0) << env;
    EXPECT_GT(rates.search_step, 0.0) << env;
    EXPECT_FALSE(rates.replay_path) << env;
  }
}

// One environment measured: the profile prices it and no other, its
// default section holding that environment's costs.
TEST(CalibrationTest, MeasuresOnlyTheEnvironmentsAskedFor) {
  CalibrationOptions options;
  options.batch_seconds = 1e-3;
  options.batches = 1;
  options.n_mcts = 2;
  options.environments = {{"mountaincar", {{"time_limit", "50"}}}};
  absl::StatusOr<Json> json = CalibrateNativeProfile(options);
  ASSERT_TRUE(json.ok()) << json.status();
  absl::StatusOr<CostProfile> profile =
      CostProfile::Parse(DumpJson(*json), "calibrated");
  ASSERT_TRUE(profile.ok()) << profile.status();
  EXPECT_EQ(json->at("costs").size(), 2u);
  EXPECT_EQ(json->at("costs").at("default").at("search_step_s"),
            json->at("costs").at("mountaincar").at("search_step_s"));
  EXPECT_TRUE(profile->CheckPrices("mountaincar").ok());
  EXPECT_FALSE(profile->CheckPrices("cartpole").ok());
  options.environments = {{"pong", {}}};
  EXPECT_TRUE(
      absl::IsInvalidArgument(CalibrateNativeProfile(options).status()));
}

TEST(CalibrationTest, RefusesEmptyMeasurements) {
  CalibrationOptions options;
  options.batches = 0;
  EXPECT_TRUE(
      absl::IsInvalidArgument(CalibrateNativeProfile(options).status()));
  options = CalibrationOptions();
  options.batch_seconds = 0.0;
  EXPECT_TRUE(
      absl::IsInvalidArgument(CalibrateNativeProfile(options).status()));
}

}  // namespace
}  // namespace ponder
