#include "learner/resume_point.h"

#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "common/checksum.h"
#include "common/file_util.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

constexpr uint32_t kFormat = 1;

}  // namespace

absl::Status WriteResumePoint(const std::string& path,
                              const proto::SessionState& state) {
  proto::ResumeFile file;
  file.set_format(kFormat);
  if (!state.SerializeToString(file.mutable_session_state())) {
    return absl::InternalError("cannot serialise a resume point");
  }
  file.set_checksum(Checksum64(file.session_state()));
  std::string bytes;
  if (!file.SerializeToString(&bytes)) {
    return absl::InternalError("cannot serialise a resume point");
  }
  return WriteFileAtomically(path, bytes);
}

absl::StatusOr<proto::SessionState> ReadResumePoint(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    return absl::NotFoundError(absl::StrCat("no resume point at ", path));
  }
  PONDER_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  proto::ResumeFile file;
  if (!file.ParseFromString(bytes)) {
    return absl::DataLossError(
        absl::StrCat(path, " is not a resume point (it does not parse)"));
  }
  if (file.format() != kFormat) {
    return absl::DataLossError(absl::StrCat(path, " has format ", file.format(),
                                            ", this build reads ", kFormat));
  }
  if (Checksum64(file.session_state()) != file.checksum()) {
    return absl::DataLossError(
        absl::StrCat(path, " is damaged: its checksum does not match"));
  }
  proto::SessionState state;
  if (!state.ParseFromString(file.session_state())) {
    return absl::DataLossError(
        absl::StrCat(path, " holds a session state that does not parse"));
  }
  return state;
}

}  // namespace ponder
