#include "rundir/run_directory.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

namespace ponder {
namespace {

constexpr char kCheckpointPrefix[] = "t";
constexpr char kCheckpointSuffix[] = ".bin";
constexpr char kStatesSuffix[] = ".states.csv";

CheckpointFile InCheckpoints(const std::string& checkpoints,
                             const std::string& seconds_text, double seconds) {
  const std::string stem =
      absl::StrCat(checkpoints, "/", kCheckpointPrefix, seconds_text);
  return {seconds, stem + kCheckpointSuffix, stem + kStatesSuffix};
}

}  // namespace

std::string RunDirectory::ResumeTraining(int64_t number) const {
  return Path(absl::StrCat("checkpoints/resume-", number, ".training"));
}

CheckpointFile RunDirectory::IntermediateCheckpoint(int64_t seconds) const {
  return InCheckpoints(checkpoints(), absl::StrCat(seconds),
                       static_cast<double>(seconds));
}

std::vector<CheckpointFile> RunDirectory::ListCheckpoints() const {
  std::vector<CheckpointFile> found;
  std::error_code error;
  for (const std::filesystem::directory_entry& entry :
       std::filesystem::directory_iterator(checkpoints(), error)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(kCheckpointPrefix) ||
        !name.ends_with(kCheckpointSuffix)) {
      continue;
    }
    const std::string seconds_text =
        name.substr(1, name.size() - 1 - (sizeof(kCheckpointSuffix) - 1));
    double seconds = 0.0;
    if (absl::SimpleAtod(seconds_text, &seconds)) {
      found.push_back(InCheckpoints(checkpoints(), seconds_text, seconds));
    }
  }
  std::sort(found.begin(), found.end(),
            [](const CheckpointFile& a, const CheckpointFile& b) {
              return a.seconds < b.seconds;
            });
  return found;
}

}  // namespace ponder
