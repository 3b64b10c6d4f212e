#include "serve/served_directory.h"

#include <filesystem>
#include <system_error>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "rundir/run_directory.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {

const char* ServedKindName(ServedKind kind) {
  return kind == ServedKind::kRun ? "run" : "sweep";
}

absl::StatusOr<ServedKind> KindOfDirectory(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_directory(path, error)) {
    return absl::NotFoundError(absl::StrCat(path, " is not a directory"));
  }
  if (std::filesystem::exists(SweepDirectory(path).spec(), error)) {
    return ServedKind::kSweep;
  }
  if (std::filesystem::exists(RunDirectory(path).config(), error)) {
    return ServedKind::kRun;
  }
  return absl::InvalidArgumentError(absl::StrCat(
      path,
      " is neither a run directory (it has no config.json) nor a sweep "
      "directory (it has no ",
      kSweepConfigFile,
      "); give the --out of a `ponder run` or a "
      "`ponder sweep`"));
}

absl::StatusOr<std::string> ResolveInside(const std::string& root,
                                          absl::string_view relative) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path base = fs::weakly_canonical(fs::absolute(root, error), error);
  if (error)
    return absl::NotFoundError(absl::StrCat(root, ": ", error.message()));
  const fs::path asked{std::string(relative)};
  if (asked.is_absolute() || asked.has_root_name()) {
    return absl::PermissionDeniedError(
        absl::StrCat("'", relative, "' is an absolute path"));
  }
  for (const fs::path& part : asked) {
    if (part == "..") {
      return absl::PermissionDeniedError(
          absl::StrCat("'", relative, "' climbs out with .."));
    }
  }
  const fs::path found = fs::weakly_canonical(base / asked, error);
  if (error) {
    return absl::NotFoundError(
        absl::StrCat("'", relative, "': ", error.message()));
  }
  const std::string base_text = base.string();
  const std::string found_text = found.string();
  if (found_text != base_text &&
      !absl::StartsWith(found_text, absl::StrCat(base_text, "/"))) {
    return absl::PermissionDeniedError(
        absl::StrCat("'", relative, "' leads outside the served directory"));
  }
  if (!fs::exists(found, error)) {
    return absl::NotFoundError(absl::StrCat("'", relative, "' does not exist"));
  }
  return found_text;
}

}  // namespace ponder
