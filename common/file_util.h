// Whole-file reads and crash-safe writes for run files and reference data.
//
//   PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile("run/config.json"));
//   PONDER_RETURN_IF_ERROR(WriteFileAtomically("run/summary.json", text));
//
// WriteFileAtomically writes `path + ".tmp"`, flushes it to disk and renames
// it over `path`, so a reader (or a crash) sees either the old file or the
// new one, never a partial write. Both names are taken relative to the
// folder, opened once, and neither is followed if it is a symbolic link: a
// link planted at either is replaced, and whatever it points to is left
// alone.
#ifndef PONDER_COMMON_FILE_UTIL_H_
#define PONDER_COMMON_FILE_UTIL_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ponder {

// The file's bytes; NotFound if it does not exist, another error naming the
// path and the system's reason otherwise.
absl::StatusOr<std::string> ReadFile(const std::string& path);
// The bytes of the file open at `fd`, from where it stands to the end,
// `path` naming it in errors; the descriptor stays open.
absl::StatusOr<std::string> ReadOpenFile(int fd, const std::string& path);

absl::Status WriteFileAtomically(const std::string& path,
                                 absl::string_view contents);

}  // namespace ponder

#endif  // PONDER_COMMON_FILE_UTIL_H_
