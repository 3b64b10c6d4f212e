#include "sweepdir/sweep_config_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {

absl::StatusOr<SweepConfig> ReadSweepConfig(const std::string& sweep_dir) {
  const std::string path = SweepDirectory(sweep_dir).spec();
  PONDER_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  absl::StatusOr<Json> json = ParseJson(text);
  absl::StatusOr<SweepConfig> spec =
      json.ok() ? SweepConfig::FromJson(*json) : json.status();
  if (!spec.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": ", spec.status().message()));
  }
  return spec;
}

absl::Status WriteSweepConfig(const std::string& sweep_dir,
                            const SweepConfig& spec) {
  return WriteFileAtomically(SweepDirectory(sweep_dir).spec(),
                             DumpJson(spec.ToJson()) + "\n");
}

absl::StatusOr<bool> WriteSweepConfigIfAbsent(const std::string& sweep_dir,
                                            const SweepConfig& spec) {
  const SweepDirectory directory(sweep_dir);
  const std::string path = directory.spec();
  // Unique per process on any node: every pod's pid may be 1.
  char host[256] = {};
  gethostname(host, sizeof(host) - 1);
  const std::string draft = directory.SpecDraft(host, getpid());
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(draft, DumpJson(spec.ToJson()) + "\n"));
  const int linked = link(draft.c_str(), path.c_str());
  const int error = errno;
  unlink(draft.c_str());
  if (linked == 0) return true;
  if (error == EEXIST) return false;
  return absl::InternalError(
      absl::StrCat("cannot create ", path, ": ", std::strerror(error)));
}

}  // namespace ponder
