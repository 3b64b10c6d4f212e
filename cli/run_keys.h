// The ephemeral CURVE keys of one `ponder run`: a key pair for its learner
// and one its actors share, made afresh for every run (a resumed one too)
// in a private directory (mode 0700) under the temporary directory, which
// goes with the object. So no other local user can join a run, loopback or
// not, and no key outlives the processes it was made for
// (docs/security.md).
//
//   PONDER_ASSIGN_OR_RETURN(RunKeys keys, RunKeys::Make());
//   options.learner_flags = keys.LearnerFlags();
//   options.actor_flags = keys.ActorFlags();
//   ... LaunchRun(options) ...  // keys must outlive the run
#ifndef PONDER_CLI_RUN_KEYS_H_
#define PONDER_CLI_RUN_KEYS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace ponder::cli {

class RunKeys {
 public:
  // Errors: no CURVE in this libzmq, or the directory cannot be made.
  static absl::StatusOr<RunKeys> Make();
  RunKeys(RunKeys&& other) noexcept;
  RunKeys& operator=(RunKeys&&) = delete;
  ~RunKeys();

  // --curve_key and --authorized_keys for `ponder learner`.
  std::vector<std::string> LearnerFlags() const;
  // --curve_key and --learner_key for `ponder actor`.
  std::vector<std::string> ActorFlags() const;

 private:
  explicit RunKeys(std::string dir) : dir_(std::move(dir)) {}
  std::string dir_;  // empty once moved from
};

}  // namespace ponder::cli

#endif  // PONDER_CLI_RUN_KEYS_H_
