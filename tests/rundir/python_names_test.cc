// plot/run_files.py must name the same columns as rundir/csv_rows.h: the
// Python scripts read run directories through it.
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "rundir/csv_rows.h"

namespace ponder {
namespace {

// The strings of the Python list assigned to `name`.
std::vector<std::string> PythonList(const std::string& source,
                                    const std::string& name) {
  const std::regex list(name + R"(\s*=\s*\[([^\]]*)\])");
  std::smatch match;
  if (!std::regex_search(source, match, list)) return {};
  const std::string body = match[1];
  const std::regex item(R"re("([^"]*)")re");
  std::vector<std::string> items;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), item);
       it != std::sregex_iterator(); ++it) {
    items.push_back((*it)[1]);
  }
  return items;
}

TEST(PythonNamesTest, RunFilesModuleMatchesTheCppColumns) {
  std::ifstream in(std::string(PONDER_SOURCE_DIR) + "/plot/run_files.py");
  ASSERT_TRUE(in.good());
  const std::string source((std::istreambuf_iterator<char>(in)),
                           std::istreambuf_iterator<char>());
  EXPECT_EQ(PythonList(source, "EPISODE_COLUMNS"), EpisodeColumns());
  EXPECT_EQ(PythonList(source, "LEARNER_COLUMNS"), LearnerColumns());
}

}  // namespace
}  // namespace ponder
