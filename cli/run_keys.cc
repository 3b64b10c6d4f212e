#include "cli/run_keys.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "transport/curve_keys.h"

namespace ponder::cli {
namespace {

constexpr char kLearner[] = "learner";
constexpr char kActor[] = "actor";
constexpr char kClients[] = "clients";

}  // namespace

absl::StatusOr<RunKeys> RunKeys::Make() {
  PONDER_RETURN_IF_ERROR(CheckCurveAvailable());
  std::error_code error;
  const std::filesystem::path temp =
      std::filesystem::temp_directory_path(error);
  if (error) {
    return absl::FailedPreconditionError(absl::StrCat(
        "no temporary directory for the run's keys: ", error.message()));
  }
  std::string dir = (temp / "ponder-run-keys-XXXXXX").string();
  // mkdtemp makes it 0700: nobody else may read the secret keys, or add a
  // key to those the learner admits.
  if (::mkdtemp(dir.data()) == nullptr) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot create a directory for the run's keys in ",
                     temp.string(), ": ", std::strerror(errno)));
  }
  RunKeys keys(dir);
  const std::string clients = absl::StrCat(dir, "/", kClients);
  if (::mkdir(clients.c_str(), 0700) != 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot create ", clients, ": ", std::strerror(errno)));
  }
  PONDER_ASSIGN_OR_RETURN(const CurveKeyPair learner, GenerateCurveKeyPair());
  PONDER_ASSIGN_OR_RETURN(const CurveKeyPair actor, GenerateCurveKeyPair());
  PONDER_RETURN_IF_ERROR(WriteCurveKeyPair(learner, dir, kLearner));
  PONDER_RETURN_IF_ERROR(WriteCurveKeyPair(actor, clients, kActor));
  return keys;
}

RunKeys::RunKeys(RunKeys&& other) noexcept
    : dir_(std::exchange(other.dir_, std::string())) {}

RunKeys::~RunKeys() {
  if (dir_.empty()) return;
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

std::vector<std::string> RunKeys::LearnerFlags() const {
  return {absl::StrCat("--curve_key=", dir_, "/", kLearner, ".key"),
          absl::StrCat("--authorized_keys=", dir_, "/", kClients)};
}

std::vector<std::string> RunKeys::ActorFlags() const {
  return {
      absl::StrCat("--curve_key=", dir_, "/", kClients, "/", kActor, ".key"),
      absl::StrCat("--learner_key=", dir_, "/", kLearner, ".pub")};
}

}  // namespace ponder::cli
