#include "http/http_server.h"

#include <sys/socket.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <thread>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "httplib.h"

namespace ponder {

absl::StatusOr<HttpBind> ParseHttpBind(absl::string_view text,
                                       absl::string_view flag) {
  HttpBind bind;
  absl::string_view port = text;
  const size_t colon = text.rfind(':');
  if (colon != absl::string_view::npos) {
    absl::string_view host = text.substr(0, colon);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
      host = host.substr(1, host.size() - 2);
    }
    if (host.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat(flag, "=", text, ": no host before the ':'"));
    }
    bind.host = std::string(host);
    port = text.substr(colon + 1);
  }
  const auto [end, error] =
      std::from_chars(port.data(), port.data() + port.size(), bind.port);
  if (port.empty() || error != std::errc() ||
      end != port.data() + port.size() || bind.port < 0 || bind.port > 65535) {
    return absl::InvalidArgumentError(
        absl::StrCat(flag, "=", text,
                     ": expected PORT or HOST:PORT with a port from 0 (any "
                     "free one) to 65535, e.g. 127.0.0.1:8080"));
  }
  return bind;
}

struct HttpServer::Impl {
  httplib::Server server;
  HttpBind bind;
  int port = -1;
  std::atomic<bool> listening_ended = false;
  std::thread thread;
};

namespace {

void Answer(const HttpResponse& answer, httplib::Response& res) {
  res.status = answer.status;
  if (answer.no_store) res.set_header("Cache-Control", "no-store");
  res.set_content(answer.body, answer.content_type);
}

HttpRequest RequestOf(const httplib::Request& req) {
  HttpRequest request{.path = req.path, .matches = {}};
  for (const auto& match : req.matches) request.matches.push_back(match.str());
  return request;
}

}  // namespace

HttpServer::HttpServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

absl::StatusOr<std::unique_ptr<HttpServer>> HttpServer::Start(
    const HttpBind& bind, int threads, std::vector<HttpRoute> routes,
    HttpHandler unrouted) {
  auto impl = std::make_unique<Impl>();
  impl->bind = bind;
  httplib::Server& server = impl->server;
  server.new_task_queue = [threads] {
    return new httplib::ThreadPool(threads);
  };
  // httplib's default adds SO_REUSEPORT, with which a second server on the
  // same port would bind too and share its requests: a taken port must be
  // an error. SO_REUSEADDR alone lets a restarted server take its port back
  // while old connections linger.
  server.set_socket_options([](int socket) {
    const int yes = 1;
    setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  for (HttpRoute& route : routes) {
    server.Get(route.pattern,
               [handler = std::move(route.handler)](const httplib::Request& req,
                                                    httplib::Response& res) {
                 Answer(handler(RequestOf(req)), res);
               });
  }
  server.set_error_handler(
      [unrouted = std::move(unrouted)](const httplib::Request& req,
                                       httplib::Response& res) {
        // Only the server's own 404 for a path no route has: a handler's
        // answer, 404 or not, stands.
        if (res.status != 404 || !res.body.empty()) return;
        Answer(unrouted ? unrouted(RequestOf(req))
                        : HttpResponse{.status = 404, .body = "not found\n"},
               res);
      });
  if (bind.port == 0) {
    impl->port = server.bind_to_any_port(bind.host);
  } else if (server.bind_to_port(bind.host, bind.port)) {
    impl->port = bind.port;
  }
  if (impl->port < 0) {
    return absl::UnavailableError(absl::StrCat(
        "cannot listen on ", bind.host, ":", bind.port,
        " (the port taken, or the host not one of this machine's)"));
  }
  Impl* raw = impl.get();
  impl->thread = std::thread([raw] {
    raw->server.listen_after_bind();
    raw->listening_ended = true;
  });
  // A stop() before the thread listens would be lost, and the join would
  // wait for ever.
  while (!raw->server.is_running() && !raw->listening_ended) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::unique_ptr<HttpServer>(new HttpServer(std::move(impl)));
}

HttpServer::~HttpServer() {
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int HttpServer::port() const { return impl_->port; }

std::string HttpServer::url() const {
  const std::string& bound = impl_->bind.host;
  const bool any = bound == "0.0.0.0" || bound == "::";
  const std::string host = any ? kLoopbackHost : bound;
  const bool ipv6 = host.find(':') != std::string::npos;
  return absl::StrCat("http://", ipv6 ? "[" : "", host, ipv6 ? "]" : "", ":",
                      impl_->port, "/");
}

}  // namespace ponder
