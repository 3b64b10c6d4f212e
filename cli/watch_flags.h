// The flags that let a person or a Prometheus server watch a run or a sweep
// as it goes: --metrics_bind (the learner's and the sweep's metrics,
// metrics/) and --serve / --serve_bind (`ponder run` and `ponder sweep`
// start the page of `ponder serve` and print its address, serve/). Defined
// once here because a flag name can only be defined once per binary.
//
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<PageServer> page,
//                           ServeIfAsked(out, ServedKind::kRun));
#ifndef PONDER_CLI_WATCH_FLAGS_H_
#define PONDER_CLI_WATCH_FLAGS_H_

#include <memory>
#include <string>

#include "absl/flags/declare.h"
#include "absl/status/statusor.h"
#include "metrics/metrics_server.h"
#include "serve/page_server.h"

ABSL_DECLARE_FLAG(std::string, metrics_bind);
ABSL_DECLARE_FLAG(bool, serve);
ABSL_DECLARE_FLAG(std::string, serve_bind);

namespace ponder::cli {

// With --serve, the page of `root` (which may not exist yet), its address
// printed on stdout; none without.
absl::StatusOr<std::unique_ptr<PageServer>> ServeIfAsked(
    const std::string& root, ServedKind kind);

// With --metrics_bind, the metrics of the sweep in `sweep_dir`, read at each
// scrape, their address printed on stdout; none without.
absl::StatusOr<std::unique_ptr<MetricsServer>> SweepMetricsIfAsked(
    const std::string& sweep_dir);

}  // namespace ponder::cli

#endif  // PONDER_CLI_WATCH_FLAGS_H_
