// `ponder serve PATH [--bind=HOST:PORT]`: the page of a run or sweep
// directory, live while it is written (serve/page_server.h), until Ctrl-C
// or SIGTERM. Exits 2 for a PATH that is neither.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "cli/own_flags.h"
#include "cli/subcommand.h"
#include "common/interrupt.h"
#include "serve/page_server.h"
#include "serve/served_directory.h"

namespace ponder::cli {
namespace {

int ServeMain(const std::vector<char*>& args) {
  if (args.size() != 1) {
    std::fprintf(stderr,
                 "usage: ponder serve RUN_OR_SWEEP_DIR [--bind=HOST:PORT]\n");
    return 2;
  }
  const std::string root = args[0];
  absl::StatusOr<ServedKind> kind = KindOfDirectory(root);
  absl::StatusOr<HttpBind> bind = ParseHttpBind(OwnFlagValue("bind"), "--bind");
  const absl::Status valid = !kind.ok() ? kind.status() : bind.status();
  if (!valid.ok()) {
    std::fprintf(stderr, "ponder serve: %s\n",
                 std::string(valid.message()).c_str());
    return 2;
  }
  InstallInterruptHandler();
  absl::StatusOr<std::unique_ptr<PageServer>> server =
      PageServer::Start(root, *kind, *bind);
  if (!server.ok()) {
    std::fprintf(stderr, "ponder serve: %s\n",
                 std::string(server.status().message()).c_str());
    return 1;
  }
  std::printf("serving the %s %s at %s (Ctrl-C stops)\n", ServedKindName(*kind),
              root.c_str(), (*server)->url().c_str());
  std::fflush(stdout);
  while (!InterruptRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return 0;
}

}  // namespace

extern const Subcommand kServeCommand = {
    .name = "serve",
    .summary = "serve the live page of a run or sweep directory (read only)",
    .flags = {},
    .run = ServeMain,
    // `ponder learner --bind` is its endpoint (cli/learner_command.cc).
    .own_flags = {{.name = "bind",
                   .help =
                       "HOST:PORT the page is served at: PORT alone "
                       "binds loopback, port 0 picks a free one (the "
                       "address is printed). An address other than loopback "
                       "lets other hosts read PATH's files.",
                   .default_value = "127.0.0.1:8080"}},
};

}  // namespace ponder::cli
