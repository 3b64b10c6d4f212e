// Reads the names a Python module of the source tree assigns, so that a test
// keeps plot/run_files.py and plot/sweep_files.py equal to the C++ names
// they copy.
//
//   const std::string source = PythonSource("plot/sweep_files.py");
//   EXPECT_EQ(PythonString(source, "SWEEP_CSV"), "sweep.csv");
//   EXPECT_EQ(PythonList(source, "SWEEP_COLUMNS"), SweepCsvColumns());
//
// Needs PONDER_SOURCE_DIR defined as the source tree.
#ifndef PONDER_TESTS_TESTING_PYTHON_NAMES_H_
#define PONDER_TESTS_TESTING_PYTHON_NAMES_H_

#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace ponder {

// The text of `path`, relative to the source tree; empty if unreadable.
inline std::string PythonSource(const std::string& path) {
  std::ifstream in(std::string(PONDER_SOURCE_DIR) + "/" + path);
  return std::string((std::istreambuf_iterator<char>(in)),
                     std::istreambuf_iterator<char>());
}

// The string literal assigned to `name` at the start of a line; empty if
// there is none.
inline std::string PythonString(const std::string& source,
                                const std::string& name) {
  const std::regex assignment("(^|\n)" + name + R"re(\s*=\s*"([^"]*)")re");
  std::smatch match;
  return std::regex_search(source, match, assignment) ? match[2].str() : "";
}

// The strings of the Python list assigned to `name`.
inline std::vector<std::string> PythonList(const std::string& source,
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

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_PYTHON_NAMES_H_
