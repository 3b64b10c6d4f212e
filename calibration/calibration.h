// `ponder calibrate`: this build's own operation costs, measured, as a cost
// profile (budget/cost_profile.h) named "native".
//
// Each cost is the median over several batches of the CPU seconds per
// operation of this build's real code: a network evaluation of one state,
// a search-step (restore + step + save of the model), the rest of a search
// trace, a real step, an episode start, a minibatch update (split into a
// fixed and a per-sample part) and the fixed cost of a training call. So a
// modeled run under the profile spends its budget about as a quiet run of
// this machine spends its CPU seconds.
//
//   CalibrationOptions options;
//   options.environments = {{"python:my_env.py:MyEnv", {}}};  // or all
//   PONDER_ASSIGN_OR_RETURN(Json profile, CalibrateNativeProfile(options));
//   WriteFileAtomically("native.json", DumpJson(profile));
#ifndef PONDER_CALIBRATION_CALIBRATION_H_
#define PONDER_CALIBRATION_CALIBRATION_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "common/env_config.h"
#include "common/json.h"

namespace ponder {

struct CalibrationOptions {
  // The environments to measure; empty: every built-in one.
  std::vector<EnvConfig> environments;
  // CPU seconds each batch of one measurement runs for, > 0.
  double batch_seconds = 0.1;
  // Batches per measurement, >= 1; the median is kept.
  int batches = 5;
  // Traces per real step while measuring the search.
  int n_mcts = 16;
  uint64_t seed = 1;
};

// The "native" profile: a default section (CartPole's costs, or those of the
// first environment measured if CartPole is not among them, and the
// training costs) and one section per environment, named as --env names it
// (so that `--cost_profile=FILE` prices a run of it), every number's source
// and the machine it was measured on in the profile.
absl::StatusOr<Json> CalibrateNativeProfile(const CalibrationOptions& options);

}  // namespace ponder

#endif  // PONDER_CALIBRATION_CALIBRATION_H_
