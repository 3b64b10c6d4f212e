// The endpoint of --metrics_bind: GET /metrics answers in Prometheus' text
// format with what `render` returns at that moment; every other path is
// 404. The server runs on a thread of its own (http/http_server.h).
//
//   PublishedMetrics published;  // the learner publishes, the server reads
//   PONDER_ASSIGN_OR_RETURN(
//       std::unique_ptr<MetricsServer> server,
//       MetricsServer::Start(bind, [&] { return published.Text(); }));
//   Log("learner", "metrics on " + server->url());
#ifndef PONDER_METRICS_METRICS_SERVER_H_
#define PONDER_METRICS_METRICS_SERVER_H_

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "absl/status/statusor.h"
#include "http/http_server.h"
#include "metrics/metric_families.h"

namespace ponder {

class MetricsServer {
 public:
  // `render` is called on the server's thread, once per scrape.
  static absl::StatusOr<std::unique_ptr<MetricsServer>> Start(
      const HttpBind& bind, std::function<std::string()> render);

  // "http://HOST:PORT/metrics".
  std::string url() const;

 private:
  explicit MetricsServer(std::function<std::string()> render)
      : render_(std::move(render)) {}

  std::function<std::string()> render_;
  std::unique_ptr<HttpServer> http_;
};

// The metrics a process publishes as it goes, for the server's thread to
// read: the last families published, with labels every sample carries.
class PublishedMetrics {
 public:
  void SetConstantLabels(MetricLabels labels);
  void Publish(const MetricFamilies& metrics);
  std::string Text() const;

 private:
  mutable std::mutex mutex_;
  MetricLabels constant_;
  std::string text_;
};

}  // namespace ponder

#endif  // PONDER_METRICS_METRICS_SERVER_H_
