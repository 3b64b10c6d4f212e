#include "metrics/metrics_server.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace ponder {

absl::StatusOr<std::unique_ptr<MetricsServer>> MetricsServer::Start(
    const HttpBind& bind, std::function<std::string()> render) {
  std::unique_ptr<MetricsServer> server(new MetricsServer(std::move(render)));
  // One worker: a scrape is a copy of a string or a read of a few files.
  MetricsServer* raw = server.get();
  PONDER_ASSIGN_OR_RETURN(
      server->http_,
      HttpServer::Start(bind, /*threads=*/1,
                        {{"/metrics", [raw](const HttpRequest&) {
                            return HttpResponse{
                                .body = raw->render_(),
                                .content_type = "text/plain; version=0.0.4",
                                .no_store = true};
                          }}}));
  return server;
}

std::string MetricsServer::url() const {
  return absl::StrCat(http_->url(), "metrics");
}

void PublishedMetrics::SetConstantLabels(MetricLabels labels) {
  std::lock_guard<std::mutex> lock(mutex_);
  constant_ = std::move(labels);
}

void PublishedMetrics::Publish(const MetricFamilies& metrics) {
  std::lock_guard<std::mutex> lock(mutex_);
  text_ = metrics.Text(constant_);
}

std::string PublishedMetrics::Text() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return text_;
}

}  // namespace ponder
