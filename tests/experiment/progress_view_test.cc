#include "experiment/progress_view.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

RunProgress Parse(const std::string& text) {
  absl::StatusOr<Json> json = ParseJson(text);
  EXPECT_TRUE(json.ok());
  absl::StatusOr<RunProgress> progress = ParseRunProgress(*json);
  EXPECT_TRUE(progress.ok()) << progress.status();
  return progress.ok() ? *progress : RunProgress();
}

TEST(ProgressViewTest, LineShowsEveryField) {
  RunProgress progress = Parse(
      R"({"time_s": 30, "budget_s": 60, "budget_kind": "cpu", "episodes": 40,
          "recent_mean_return": 120.5, "traces_per_s": 51000,
          "updates_per_s": 900, "weights_version": 41, "actors_joined": 1,
          "actors_expected": 1, "state": "running"})");
  const std::string line = FormatProgressLine(progress, 10);
  EXPECT_THAT(line, HasSubstr(ProgressBar(0.5, 10)));
  EXPECT_THAT(line, HasSubstr("cpu"));
  EXPECT_THAT(line, HasSubstr("40 episodes"));
  EXPECT_THAT(line, HasSubstr("120.5"));
  EXPECT_THAT(line, HasSubstr(HumanRate(51000) + " traces/s"));
  EXPECT_THAT(line, HasSubstr("900 updates/s"));
  EXPECT_THAT(line, HasSubstr("v41"));
}

TEST(ProgressViewTest, WaitingShowsActorsAndNullReturnIsADash) {
  RunProgress waiting = Parse(
      R"({"time_s": 0, "budget_s": 60, "recent_mean_return": null,
          "actors_joined": 1, "actors_expected": 3,
          "state": "waiting_for_actors"})");
  EXPECT_FALSE(waiting.recent_mean_return.has_value());
  EXPECT_THAT(FormatProgressLine(waiting, 10), HasSubstr("1/3"));
  waiting.state = "running";
  EXPECT_THAT(FormatProgressLine(waiting, 10), HasSubstr("return -"));
}

TEST(ProgressViewTest, MissingStateIsAnError) {
  absl::StatusOr<Json> json = ParseJson(R"({"time_s": 1, "budget_s": 2})");
  ASSERT_TRUE(json.ok());
  absl::StatusOr<RunProgress> progress = ParseRunProgress(*json);
  ASSERT_FALSE(progress.ok());
  EXPECT_THAT(progress.status().message(), HasSubstr("state"));
}

TEST(ProgressBarTest, FillsInProportionAndClamps) {
  EXPECT_EQ(ProgressBar(0.0, 4), "[....]");
  EXPECT_EQ(ProgressBar(0.5, 4), "[##..]");
  EXPECT_EQ(ProgressBar(1.7, 4), "[####]");
  EXPECT_EQ(ProgressBar(-1.0, 4), "[....]");
  EXPECT_THAT(HumanRate(2.5e6), HasSubstr("M"));
  EXPECT_THAT(HumanRate(900), Not(HasSubstr("k")));
}

}  // namespace
}  // namespace ponder
