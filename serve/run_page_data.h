// The data of a run's page (`ponder serve`), as JSON, read through the run
// directory's owners (rundir/): its settings, whether it is live, its
// progress, summary and budget report (and the report so far, while it
// goes on) as their records write them, its
// episodes and learner rows so far (a half-written last line left out), the
// actors that played, and the start of the final-performance window.
//
//   Json data = RunPageData("sweeps/cp/runs/n8-s1");
//   data["episodes"]["return"][0];  // the first episode's return
//
// A file the run has not written yet is null; one that does not read is
// null too, with its error in "errors". docs/serve.md lists every key.
#ifndef PONDER_SERVE_RUN_PAGE_DATA_H_
#define PONDER_SERVE_RUN_PAGE_DATA_H_

#include <string>

#include "absl/status/statusor.h"
#include "common/json.h"

namespace ponder {

Json RunPageData(const std::string& run_dir);

// RaceCar: the policy-entropy map (experiment/policy_entropy.h) of the
// run's newest checkpoint, as {checkpoint, xs, ys, entropy, num_actions};
// NotFound before its first checkpoint.
absl::StatusOr<Json> EntropyMapData(const std::string& run_dir);

}  // namespace ponder

#endif  // PONDER_SERVE_RUN_PAGE_DATA_H_
