// `ponder serve PATH [--bind=HOST:PORT]`: the page of a run or sweep
// directory, live while it is written (serve/page_server.h), until Ctrl-C
// or SIGTERM. Exits 2 for a PATH that is neither.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "cli/flag_values.h"
#include "cli/subcommand.h"
#include "common/interrupt.h"
#include "serve/page_server.h"
#include "serve/served_directory.h"

// The learner's flag (cli/learner_command.cc), here HOST:PORT of the page.
ABSL_DECLARE_FLAG(std::string, bind);

namespace ponder::cli {
namespace {

constexpr char kDefaultServeBind[] = "127.0.0.1:8080";

int ServeMain(const std::vector<char*>& args) {
  if (args.size() != 1) {
    std::fprintf(stderr,
                 "usage: ponder serve RUN_OR_SWEEP_DIR [--bind=HOST:PORT]\n");
    return 2;
  }
  const std::string root = args[0];
  absl::StatusOr<ServedKind> kind = KindOfDirectory(root);
  const std::string bind_text = FlagGivenOnCommandLine("bind")
                                    ? absl::GetFlag(FLAGS_bind)
                                    : kDefaultServeBind;
  absl::StatusOr<HttpBind> bind = ParseHttpBind(bind_text, "--bind");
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
    .flags = {"bind"},
    .run = ServeMain,
};

}  // namespace ponder::cli
