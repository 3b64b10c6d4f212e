#include "cli/flag_values.h"

#include "absl/flags/commandlineflag.h"
#include "absl/flags/internal/parse.h"
#include "absl/flags/reflection.h"

namespace ponder::cli {

std::string FlagValue(std::string_view name) {
  absl::CommandLineFlag* flag =
      absl::FindCommandLineFlag(absl::string_view(name.data(), name.size()));
  return flag == nullptr ? std::string() : flag->CurrentValue();
}

bool FlagGivenOnCommandLine(std::string_view name) {
  // Abseil 20220623 has no public way to ask this.
  return absl::flags_internal::WasPresentOnCommandLine(
      absl::string_view(name.data(), name.size()));
}

}  // namespace ponder::cli
