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
    const ChargeRates rates = profile->RatesFor(env, 1.0e5);
    EXPECT_GT(rates.evaluation, 0.0) << env;
    EXPECT_GT(rates.search_step, 0.0) << env;
    EXPECT_FALSE(rates.replay_path) << env;
  }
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
