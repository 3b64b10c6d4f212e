// A small HTTP server on a thread of its own, for `ponder serve`'s page
// (serve/) and the metrics of `--metrics_bind` (metrics/): where it binds
// (HOST:PORT, loopback when only a port is given), the GET routes its user
// gives, stopped and joined when destroyed. cpp-httplib serves behind it;
// its header stays out of this one (it includes <resolv.h>, whose `_res`
// macro breaks Eigen).
//
//   PONDER_ASSIGN_OR_RETURN(HttpBind bind, ParseHttpBind("0", "--flag"));
//   std::vector<HttpRoute> routes = {
//       {"/metrics", [](const HttpRequest&) {
//          return HttpResponse{.body = Text(), .content_type = "text/plain"};
//        }}};
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<HttpServer> server,
//                           HttpServer::Start(bind, 1, routes));
//   std::printf("%s\n", server->url().c_str());  // http://127.0.0.1:41234/
#ifndef PONDER_HTTP_HTTP_SERVER_H_
#define PONDER_HTTP_HTTP_SERVER_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ponder {

// The host a bind without one listens on: this machine only.
inline constexpr char kLoopbackHost[] = "127.0.0.1";

struct HttpBind {
  std::string host = kLoopbackHost;
  int port = 0;  // 0: the system picks a free one
};

// "PORT", "HOST:PORT" or "[IPV6]:PORT"; errors name `flag`.
absl::StatusOr<HttpBind> ParseHttpBind(absl::string_view text,
                                       absl::string_view flag);

struct HttpRequest {
  std::string path;  // decoded ("%2e" is '.'), without the query
  // The route's pattern's groups: [0] the whole path, [1] the first group.
  std::vector<std::string> matches;
};

struct HttpResponse {
  int status = 200;
  std::string body;
  std::string content_type = "text/plain; charset=utf-8";
  // Data that change as a run goes on: no cache may keep them.
  bool no_store = false;
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

struct HttpRoute {
  std::string pattern;  // a regular expression the whole path must match
  HttpHandler handler;
};

class HttpServer {
 public:
  // Binds (an error names the address) and answers GETs on a thread with
  // `threads` workers: each by the first route whose pattern matches its
  // path, else by `unrouted` (a plain 404 when none is given).
  static absl::StatusOr<std::unique_ptr<HttpServer>> Start(
      const HttpBind& bind, int threads, std::vector<HttpRoute> routes,
      HttpHandler unrouted = nullptr);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  int port() const;
  // "http://HOST:PORT/" as a browser on this machine reaches it.
  std::string url() const;

 private:
  struct Impl;
  explicit HttpServer(std::unique_ptr<Impl> impl);

  std::unique_ptr<Impl> impl_;
};

}  // namespace ponder

#endif  // PONDER_HTTP_HTTP_SERVER_H_
