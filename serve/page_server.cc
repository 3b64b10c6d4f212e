#include "serve/page_server.h"

#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "serve/page_assets.h"
#include "serve/run_page_data.h"
#include "serve/sweep_page_data.h"

namespace ponder {
namespace {

constexpr char kJson[] = "application/json";
constexpr char kHtml[] = "text/html; charset=utf-8";

// Page requests from several tabs, each a few files' read.
constexpr int kWorkers = 4;

const char* ContentType(absl::string_view path) {
  struct Type {
    absl::string_view suffix;
    const char* type;
  };
  static constexpr Type kTypes[] = {{".png", "image/png"},
                                    {".svg", "image/svg+xml"},
                                    {".json", kJson},
                                    {".csv", "text/csv; charset=utf-8"},
                                    {".md", "text/markdown; charset=utf-8"},
                                    {".js", "text/javascript"},
                                    {".css", "text/css"},
                                    {".html", kHtml}};
  for (const Type& type : kTypes) {
    if (absl::EndsWith(path, type.suffix)) return type.type;
  }
  return "text/plain; charset=utf-8";
}

// 404, and a line in the log for a path that tried to leave PATH.
HttpResponse NotFound(const HttpRequest& request, const absl::Status& why) {
  if (absl::IsPermissionDenied(why)) {
    Log(kServeLog, absl::StrCat("refused ", request.path, ": ", why.message()));
  }
  return {.status = 404,
          .body = absl::StrCat("not found: ", request.path, "\n")};
}

HttpResponse JsonAnswer(const Json& json) {
  return {.body = DumpJson(json), .content_type = kJson, .no_store = true};
}

// The directory's own name, for the page's title ("n8-s1" of "runs/n8-s1/").
std::string ServedName(const std::string& root) {
  std::filesystem::path path = std::filesystem::path(root).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();
  return path.filename().string();
}

// The page of a build without one: where its data are.
constexpr char kNoPageHtml[] =
    "<!doctype html><title>ponder serve</title><p>This ponder was built "
    "without its page (-DPONDER_SERVE_PAGE=OFF; scripts/setup.sh installs "
    "the chart library it needs). The data are served as JSON at "
    "<a href=\"/api/root\">/api/root</a>, /api/run, /api/sweep.</p>";

// The route's group 1, or "" for the route without one.
std::string Group(const HttpRequest& request) {
  return request.matches.size() > 1 ? request.matches[1] : "";
}

}  // namespace

absl::StatusOr<std::unique_ptr<PageServer>> PageServer::Start(
    const std::string& root, ServedKind kind, const HttpBind& bind) {
  std::unique_ptr<PageServer> server(new PageServer(root, kind));
  const PageServer* self = server.get();
  // A run of PATH: PATH itself for a run, a run directory under it for a
  // sweep's.
  const auto run_dir =
      [self](const std::string& relative) -> absl::StatusOr<std::string> {
    if (relative.empty() && self->kind_ == ServedKind::kRun) return self->root_;
    PONDER_ASSIGN_OR_RETURN(std::string dir,
                            ResolveInside(self->root_, relative));
    PONDER_ASSIGN_OR_RETURN(ServedKind found, KindOfDirectory(dir));
    if (found != ServedKind::kRun) {
      return absl::NotFoundError(absl::StrCat("'", relative, "' is no run"));
    }
    return dir;
  };
  const HttpHandler page = [](const HttpRequest&) {
    return HttpResponse{.body = kHasPage ? kPageHtml : kNoPageHtml,
                        .content_type = kHtml};
  };
  const HttpHandler asset = [](const HttpRequest& request) {
    const std::string name = Group(request);
    const char* text = name == "page.js"         ? kPageScript
                       : name == "page.css"      ? kPageStyle
                       : name == "uPlot.min.js"  ? kUplotScript
                       : name == "uPlot.min.css" ? kUplotStyle
                                                 : nullptr;
    if (text == nullptr || !kHasPage) {
      return NotFound(request, absl::NotFoundError("no such asset"));
    }
    return HttpResponse{.body = text, .content_type = ContentType(name)};
  };
  const HttpHandler root_data = [self](const HttpRequest&) {
    return JsonAnswer(Json{{"kind", ServedKindName(self->kind_)},
                           {"name", ServedName(self->root_)},
                           {"uplot", std::string(kUplotVersion)}});
  };
  const HttpHandler run_data = [run_dir](const HttpRequest& request) {
    absl::StatusOr<std::string> dir = run_dir(Group(request));
    if (!dir.ok()) return NotFound(request, dir.status());
    return JsonAnswer(RunPageData(*dir));
  };
  const HttpHandler entropy = [run_dir](const HttpRequest& request) {
    absl::StatusOr<std::string> dir = run_dir(Group(request));
    if (!dir.ok()) return NotFound(request, dir.status());
    absl::StatusOr<Json> map = EntropyMapData(*dir);
    if (!map.ok()) return NotFound(request, map.status());
    return JsonAnswer(*map);
  };
  const HttpHandler sweep_data = [self](const HttpRequest& request) {
    if (self->kind_ != ServedKind::kSweep) {
      return NotFound(request, absl::NotFoundError("not a sweep"));
    }
    absl::StatusOr<Json> data = SweepPageData(self->root_);
    // A sweep that has not written sweep.json yet has nothing to show.
    if (!data.ok()) {
      return JsonAnswer(Json{
          {"kind", "sweep"},
          {"errors", Json::array({std::string(data.status().message())})}});
    }
    return JsonAnswer(*data);
  };
  const HttpHandler file = [self](const HttpRequest& request) {
    absl::StatusOr<std::string> path =
        ResolveInside(self->root_, Group(request));
    std::error_code error;
    if (path.ok() && !std::filesystem::is_regular_file(*path, error)) {
      path = absl::NotFoundError("not a file");
    }
    if (!path.ok()) return NotFound(request, path.status());
    absl::StatusOr<std::string> text = ReadFile(*path);
    if (!text.ok()) return NotFound(request, text.status());
    return HttpResponse{.body = *std::move(text),
                        .content_type = ContentType(*path),
                        .no_store = true};
  };
  // Any other path: 404, logged if it tried to climb out.
  const HttpHandler unrouted = [](const HttpRequest& request) {
    return NotFound(request, absl::StrContains(request.path, "..")
                                 ? absl::PermissionDeniedError(
                                       "outside the served directory")
                                 : absl::NotFoundError("no such page"));
  };
  PONDER_ASSIGN_OR_RETURN(server->http_,
                          HttpServer::Start(bind, kWorkers,
                                            {{"/", page},
                                             {R"(/run/(.+)/)", page},
                                             {R"(/assets/([\w.]+))", asset},
                                             {"/api/root", root_data},
                                             {"/api/run", run_data},
                                             {R"(/api/run/(.+))", run_data},
                                             {"/api/entropy", entropy},
                                             {R"(/api/entropy/(.+))", entropy},
                                             {"/api/sweep", sweep_data},
                                             {R"(/files/(.+))", file}},
                                            unrouted));
  return server;
}

}  // namespace ponder
