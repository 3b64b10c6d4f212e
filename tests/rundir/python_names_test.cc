// plot/run_files.py must name the same files and columns as rundir/: the
// Python scripts read run directories through it.
#include "tests/testing/python_names.h"

#include <string>

#include "gtest/gtest.h"
#include "rundir/csv_rows.h"
#include "rundir/run_directory.h"

namespace ponder {
namespace {

TEST(PythonNamesTest, RunFilesModuleMatchesTheCppNames) {
  const std::string source = PythonSource("plot/run_files.py");
  ASSERT_FALSE(source.empty());
  const RunDirectory run("D");
  EXPECT_EQ("D/" + PythonString(source, "CONFIG_JSON"), run.config());
  EXPECT_EQ("D/" + PythonString(source, "PROGRESS_JSON"), run.progress());
  EXPECT_EQ("D/" + PythonString(source, "EPISODES_CSV"), run.episodes());
  EXPECT_EQ("D/" + PythonString(source, "LEARNER_CSV"), run.learner());
  EXPECT_EQ("D/" + PythonString(source, "BUDGET_JSON"), run.budget());
  EXPECT_EQ("D/" + PythonString(source, "SUMMARY_JSON"), run.summary());
  EXPECT_EQ(PythonList(source, "EPISODE_COLUMNS"), EpisodeColumns());
  EXPECT_EQ(PythonList(source, "LEARNER_COLUMNS"), LearnerColumns());
}

}  // namespace
}  // namespace ponder
