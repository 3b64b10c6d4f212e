#include "sweepdir/sweep_directory.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace ponder {

std::string SweepDirectory::SpecDraft(const std::string& host, int pid) const {
  return absl::StrCat(spec(), ".", host, ".", pid);
}

std::string SweepDirectory::EntropyGridFile(int n_mcts, int seed,
                                            double seconds) {
  return absl::StrFormat("entropy_n%d_s%d_t%g.csv", n_mcts, seed, seconds);
}

std::string SweepDirectory::StatesFile(int n_mcts, int seed, double seconds) {
  return absl::StrFormat("states_n%d_s%d_t%g.csv", n_mcts, seed, seconds);
}

bool SweepDirectory::LeftBeforeSpec(std::string_view name) {
  return name == kSweepLockFile || name == kRunLocks ||
         name.starts_with(absl::StrCat(kSweepConfigFile, "."));
}

}  // namespace ponder
