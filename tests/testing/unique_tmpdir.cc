// Linked into every GoogleTest executable (see ponder_test in CMakeLists.txt):
// gives each test process its own TEST_TMPDIR, which ::testing::TempDir()
// returns. CTest runs every discovered test as a separate process, several
// at once, so tests that write fixed names under TempDir() would otherwise
// race on the same files. The folder is removed when the process exits.
#include <stdlib.h>

#include <filesystem>
#include <string>

namespace {

std::string* created = nullptr;

void RemoveCreated() {
  std::error_code ignored;
  std::filesystem::remove_all(*created, ignored);
}

const bool kTmpDirSet = [] {
  std::string pattern = "/tmp/ponder-test-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) return false;
  created = new std::string(pattern);
  setenv("TEST_TMPDIR", created->c_str(), /*overwrite=*/1);
  atexit(RemoveCreated);
  return true;
}();

}  // namespace
