#include "learner/resume_point.h"

#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "common/checksum.h"
#include "common/file_util.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

// 2: bound to its run (RunMark).
constexpr uint32_t kFormat = 2;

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

RunMark MarkOf(const proto::SessionState& state) {
  RunMark mark;
  mark.run_id = state.run_id();
  for (const proto::Setting& setting : state.settings()) {
    mark.settings[setting.name()] = setting.value();
  }
  mark.episodes = {state.episode_rows(), state.episodes_checksum()};
  mark.learner = {state.learner_rows(), state.learner_checksum()};
  return mark;
}

void SetMark(const RunMark& mark, proto::SessionState* state) {
  state->set_run_id(mark.run_id);
  state->clear_settings();
  for (const auto& [name, text] : mark.settings) {
    proto::Setting* setting = state->add_settings();
    setting->set_name(name);
    setting->set_value(text);
  }
  state->set_episode_rows(mark.episodes.rows);
  state->set_episodes_checksum(mark.episodes.checksum);
  state->set_learner_rows(mark.learner.rows);
  state->set_learner_checksum(mark.learner.checksum);
}

}  // namespace ponder
