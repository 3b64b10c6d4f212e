#include "experiment/paper_defaults.h"

#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace ponder {

absl::StatusOr<ExplorationSchedule> PaperExploration(
    std::string_view env_name) {
  if (env_name == "cartpole") return ExplorationSchedule{0.8, 0.05, 500};
  if (env_name == "mountaincar") return ExplorationSchedule{5.0, 0.5, 5000};
  if (env_name == "racecar") return ExplorationSchedule{1.0, 0.05, 1500};
  return absl::InvalidArgumentError(absl::StrCat(
      "no paper exploration schedule for environment '", std::string(env_name),
      "' (known: cartpole, mountaincar, racecar)"));
}

}  // namespace ponder
