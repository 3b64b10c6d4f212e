// For the fuzz targets that read files: a folder of the fuzz process's own
// (removed when it exits), and a plain in-place write. Each input is written
// there and read back with the real reader.
//
//   static const std::string path = FuzzTmpDir() + "/checkpoint.bin";
//   OverwriteFile(path, input);
//   ReadCheckpoint(path) ...
#ifndef PONDER_FUZZ_FUZZ_FILES_H_
#define PONDER_FUZZ_FUZZ_FILES_H_

#include <stdlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "absl/strings/string_view.h"

namespace ponder {

inline const std::string& FuzzTmpDir() {
  static const std::string* dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern =
        std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") +
        "/ponder-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    auto* created = new std::string(pattern);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(FuzzTmpDir(), ignored);
    });
    return created;
  }();
  return *dir;
}

// Truncates and rewrites `path` (hard links to it see the new bytes). Not
// WriteFileAtomically (common/file_util.h): a sync per input would make
// fuzzing crawl, and a rename would break the links.
inline void OverwriteFile(const std::string& path, absl::string_view bytes) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr ||
      std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size() ||
      std::fclose(file) != 0) {
    std::abort();
  }
}

}  // namespace ponder

#endif  // PONDER_FUZZ_FUZZ_FILES_H_
