#include "cli/watch_flags.h"

#include <cstdio>

#include "absl/flags/flag.h"
#include "common/status_macros.h"
#include "metrics/sweep_metrics.h"

ABSL_FLAG(std::string, metrics_bind, "",
          "Serve Prometheus metrics at http://HOST:PORT/metrics (learner: "
          "the run's; sweep: every run's, from their files). PORT alone "
          "binds loopback; port 0 picks a free one, which the log says. "
          "Empty: no metrics.");
ABSL_FLAG(bool, serve, false,
          "Serve the page of the run or sweep directory --out while it runs "
          "(as `ponder serve` would) and print its address.");
ABSL_FLAG(std::string, serve_bind, "127.0.0.1:0",
          "With --serve: HOST:PORT of the page (PORT alone binds loopback; "
          "port 0 picks a free one).");

namespace ponder::cli {

absl::StatusOr<std::unique_ptr<PageServer>> ServeIfAsked(
    const std::string& root, ServedKind kind) {
  if (!absl::GetFlag(FLAGS_serve)) return nullptr;
  PONDER_ASSIGN_OR_RETURN(
      const HttpBind bind,
      ParseHttpBind(absl::GetFlag(FLAGS_serve_bind), "--serve_bind"));
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<PageServer> page,
                          PageServer::Start(root, kind, bind));
  std::printf("page: %s\n", page->url().c_str());
  std::fflush(stdout);
  return page;
}

absl::StatusOr<std::unique_ptr<MetricsServer>> SweepMetricsIfAsked(
    const std::string& sweep_dir) {
  const std::string text = absl::GetFlag(FLAGS_metrics_bind);
  if (text.empty()) return nullptr;
  PONDER_ASSIGN_OR_RETURN(const HttpBind bind,
                          ParseHttpBind(text, "--metrics_bind"));
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<MetricsServer> metrics,
                          MetricsServer::Start(bind, [sweep_dir] {
                            return SweepMetricsText(sweep_dir);
                          }));
  std::printf("metrics: %s\n", metrics->url().c_str());
  std::fflush(stdout);
  return metrics;
}

}  // namespace ponder::cli
