// `ponder serve PATH`: a read-only HTTP server of one run or sweep
// directory's page and data, refreshed by the page while they are written.
//
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<PageServer> server,
//                           PageServer::Start("sweeps/cp", ServedKind::kSweep,
//                                             bind));
//   std::printf("page: %s\n", server->url().c_str());
//
// Paths: / (the page of PATH), /run/DIR/ (the page of the run in PATH/DIR,
// a sweep's run), /assets/* (the page's script and style and uPlot's),
// /api/root ({kind, name, page}), /api/run and /api/run/DIR
// (serve/run_page_data.h), /api/entropy and /api/entropy/DIR (RaceCar's
// policy-entropy map), /api/sweep (serve/sweep_page_data.h), /files/FILE (a
// file of PATH as it is, e.g. figures/tradeoff.png). Only GET; a path
// outside PATH is refused with 404 and logged (common/log.h), as is any
// path that names nothing.
#ifndef PONDER_SERVE_PAGE_SERVER_H_
#define PONDER_SERVE_PAGE_SERVER_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "http/http_server.h"
#include "serve/served_directory.h"

namespace ponder {

// The process name on the server's log lines.
inline constexpr char kServeLog[] = "serve";

class PageServer {
 public:
  // `root` need not exist yet (`ponder run --serve` starts before its
  // run does): its data are then empty until it is written.
  static absl::StatusOr<std::unique_ptr<PageServer>> Start(
      const std::string& root, ServedKind kind, const HttpBind& bind);

  std::string url() const { return http_->url(); }

 private:
  PageServer(std::string root, ServedKind kind)
      : root_(std::move(root)), kind_(kind) {}

  std::string root_;
  ServedKind kind_;
  std::unique_ptr<HttpServer> http_;
};

}  // namespace ponder

#endif  // PONDER_SERVE_PAGE_SERVER_H_
