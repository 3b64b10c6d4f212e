// The data of a sweep's page (`ponder serve`), as JSON, read through the
// sweep directory's owners (sweepdir/) and aggregated as `ponder sweep`
// aggregates (experiment/sweep_report.h): the grid, the trade-off rows
// (final performance per combination of the extra axes, rule and n_mcts,
// mean and standard error, each combination's best marked), the table of
// results.md, and every run of the grid with its axes and state (finished,
// live with its progress, dead, not started: missing).
//
//   PONDER_ASSIGN_OR_RETURN(Json data, SweepPageData("sweeps/cartpole"));
//   data["rows"][0]["mean_final"];
//
// docs/serve.md lists every key.
#ifndef PONDER_SERVE_SWEEP_PAGE_DATA_H_
#define PONDER_SERVE_SWEEP_PAGE_DATA_H_

#include <string>

#include "absl/status/statusor.h"
#include "common/json.h"

namespace ponder {

// An error if sweep.json does not read; a finished run whose files do not
// read is named in "errors" and left out of the rows.
absl::StatusOr<Json> SweepPageData(const std::string& sweep_dir);

}  // namespace ponder

#endif  // PONDER_SERVE_SWEEP_PAGE_DATA_H_
