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
//   PONDER_ASSIGN_OR_RETURN(Json profile, CalibrateNativeProfile(options));
//   WriteFileAtomically("native.json", DumpJson(profile));
#ifndef PONDER_CALIBRATION_CALIBRATION_H_
#define PONDER_CALIBRATION_CALIBRATION_H_

#include <cstdint>

#include "absl/status/statusor.h"
#include "common/json.h"

namespace ponder {

struct CalibrationOptions {
  // CPU seconds each batch of one measurement runs for, > 0.
  double batch_seconds = 0.1;
  // Batches per measurement, >= 1; the median is kept.
  int batches = 5;
  // Traces per real step while measuring the search.
  int n_mcts = 16;
  uint64_t seed = 1;
};

// The "native" profile: a default section (CartPole's costs and the
// training costs) and one section per environment, every number's source
// and the machine it was measured on in the profile.
absl::StatusOr<Json> CalibrateNativeProfile(const CalibrationOptions& options);

}  // namespace ponder

#endif  // PONDER_CALIBRATION_CALIBRATION_H_
