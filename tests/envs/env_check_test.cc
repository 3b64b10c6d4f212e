// `ponder check-env`'s checks (envs/env_check.h): every built-in environment
// and the example plugins pass; each deliberately broken plugin fails the
// check its fault breaks, naming the fault.
#include "envs/env_check.h"

#include <string>

#include "envs/registry.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

EnvCheckReport CheckOrDie(const EnvConfig& config) {
  absl::StatusOr<EnvCheckReport> report = CheckEnvironment(config, {});
  EXPECT_TRUE(report.ok()) << report.status();
  return report.ok() ? *std::move(report) : EnvCheckReport{};
}

const EnvCheck* Find(const EnvCheckReport& report, const std::string& name) {
  for (const EnvCheck& check : report.checks) {
    if (check.name == name) return &check;
  }
  ADD_FAILURE() << "no check " << name << " in\n" << report.Text();
  return nullptr;
}

TEST(EnvCheckTest, EveryBuiltInAndTheExamplePluginsPass) {
  std::vector<std::string> names = EnvironmentNames();
  names.push_back("plugin:" PONDER_EXAMPLES_DIR "/catch.so");
  names.push_back("plugin:" PONDER_EXAMPLES_DIR "/cartpole.so");
  for (const std::string& name : names) {
    const EnvCheckReport report = CheckOrDie({name, {}});
    EXPECT_TRUE(report.passed()) << report.Text();
    EXPECT_EQ(report.checks.size(), 6u) << report.Text();
    ASSERT_TRUE(report.costs.has_value()) << report.Text();
    EXPECT_GT(report.costs->step_s, 0.0);
    EXPECT_GT(report.costs->snapshot_bytes, sizeof(Snapshot));
    EXPECT_THAT(report.Text(), HasSubstr("6 of 6 checks passed"));
    EXPECT_EQ(report.file_hash.empty(), name.find("plugin:") != 0) << name;
  }
}

TEST(EnvCheckTest, OptionsReachTheEnvironment) {
  const EnvCheckReport report = CheckOrDie(
      {"plugin:" PONDER_EXAMPLES_DIR "/catch.so", {{"options", "rows=6"}}});
  EXPECT_TRUE(report.passed()) << report.Text();
  EXPECT_EQ(report.spec.observation_size, 30);
  EXPECT_THAT(report.Text(), HasSubstr("observation 30 values, 3 actions"));
}

EnvCheckReport CheckBroken(const std::string& fault) {
  return CheckOrDie(
      {"plugin:" PONDER_TEST_PLUGIN_DIR "/broken_catch_" + fault + ".so", {}});
}

TEST(EnvCheckTest, ARestoreThatForgetsAFieldFails) {
  const EnvCheckReport report = CheckBroken("restore");
  EXPECT_FALSE(report.passed());
  const EnvCheck* check = Find(report, "save_restore_exact");
  ASSERT_NE(check, nullptr);
  EXPECT_FALSE(check->passed);
  EXPECT_THAT(check->detail, HasSubstr("the restored observation"));
  EXPECT_TRUE(Find(report, "reset_deterministic")->passed) << report.Text();
  EXPECT_THAT(report.Text(), HasSubstr("FAIL save_restore_exact: seed "));
}

TEST(EnvCheckTest, AnObservationOutOfBoundsFails) {
  const EnvCheckReport report = CheckBroken("observe");
  EXPECT_FALSE(report.passed());
  // The loader refuses the observation: every check's first step says why.
  for (const char* name : {"reset_deterministic", "observation_bounds"}) {
    const EnvCheck* check = Find(report, name);
    ASSERT_NE(check, nullptr);
    EXPECT_FALSE(check->passed);
    EXPECT_THAT(check->detail,
                HasSubstr("observe after reset: observation value 47 is 2, "
                          "outside its declared bounds [0, 1]"));
  }
  EXPECT_FALSE(report.costs.has_value());
}

TEST(EnvCheckTest, ANonDeterministicResetFails) {
  const EnvCheckReport report = CheckBroken("reset");
  EXPECT_FALSE(report.passed());
  const EnvCheck* check = Find(report, "reset_deterministic");
  ASSERT_NE(check, nullptr);
  EXPECT_FALSE(check->passed);
  // Reset again in the same instance or in another (whichever draw differs
  // first).
  EXPECT_THAT(check->detail, HasSubstr("after the reset: observation value"));
  EXPECT_TRUE(Find(report, "save_restore_exact")->passed) << report.Text();
}

TEST(EnvCheckTest, AnEnvironmentThatCannotBeMadeIsAnError) {
  EXPECT_FALSE(CheckEnvironment({"nosuchenv", {}}, {}).ok());
  EXPECT_FALSE(
      CheckEnvironment(
          {"plugin:" PONDER_TEST_PLUGIN_DIR "/faulty_create.so", {}}, {})
          .ok());
}

}  // namespace
}  // namespace ponder
