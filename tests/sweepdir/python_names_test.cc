// plot/sweep_files.py must name the same files and columns as sweepdir/:
// the Python scripts read sweep directories through it.
#include "tests/testing/python_names.h"

#include <string>

#include "gtest/gtest.h"
#include "sweepdir/sweep_directory.h"
#include "sweepdir/sweep_tables.h"

namespace ponder {
namespace {

TEST(PythonNamesTest, SweepFilesModuleMatchesTheCppNames) {
  const std::string source = PythonSource("plot/sweep_files.py");
  ASSERT_FALSE(source.empty());
  const SweepDirectory sweep("D");
  EXPECT_EQ("D/" + PythonString(source, "SWEEP_JSON"), sweep.spec());
  EXPECT_EQ("D/" + PythonString(source, "SWEEP_CSV"), sweep.sweep_csv());
  EXPECT_EQ("D/" + PythonString(source, "RESULTS_MD"), sweep.results());
  EXPECT_EQ("D/" + PythonString(source, "RUNS"), sweep.runs());
  EXPECT_EQ("D/" + PythonString(source, "RUNS") + "/n8-s1", sweep.Run("n8-s1"));
  EXPECT_EQ("D/" + PythonString(source, "FIGURES"), sweep.figures());
  EXPECT_EQ("D/" + PythonString(source, "FIGURE_DATA"), sweep.figure_data());
  EXPECT_EQ(sweep.FigureData(PythonString(source, "ENTROPY_INDEX_FILE")),
            sweep.entropy_index());
  EXPECT_EQ("D/" + PythonString(source, "AGGREGATE_MANIFESTS"),
            sweep.aggregate());
  EXPECT_EQ(PythonList(source, "SWEEP_COLUMNS"), SweepCsvColumns());
}

}  // namespace
}  // namespace ponder
