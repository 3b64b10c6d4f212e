// libFuzzer target: the files a run directory holds, as `ponder run`, the
// sweeps and the figures read them back (rundir/run_reader.h). Each input
// becomes every file at once (summary.json, progress.json, budget.json,
// config.json, episodes.csv, learner.csv and endpoint are hard links to one
// file) and every reader reads it; JSON that parses is also written back
// with DumpJson. Any input must read or give an error: a crash, an escaping
// exception or a sanitizer report is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "absl/strings/string_view.h"
#include "common/json.h"
#include "fuzz/fuzz_files.h"
#include "rundir/run_directory.h"
#include "rundir/run_reader.h"

namespace ponder {
namespace {

// The run directory, its files linked to one; returns that file's path.
const std::string& RunFile() {
  static const std::string* file = [] {
    const RunDirectory run(FuzzTmpDir());
    auto* path = new std::string(run.summary());
    OverwriteFile(*path, "");
    for (const std::string& name :
         {run.progress(), run.budget(), run.config(), run.episodes(),
          run.learner(), run.endpoint()}) {
      if (link(path->c_str(), name.c_str()) != 0) std::abort();
    }
    return path;
  }();
  return *file;
}

void ReadAll(absl::string_view bytes) {
  OverwriteFile(RunFile(), bytes);
  const std::string& dir = FuzzTmpDir();
  ReadRunSummary(dir).IgnoreError();
  ReadRunProgress(dir).IgnoreError();
  ReadBudgetReport(dir).IgnoreError();
  ReadEpisodes(dir).IgnoreError();
  ReadLearnerRows(dir).IgnoreError();
  ReadEndpoint(dir).IgnoreError();
  RunFinished(dir);
  ReadRunConfig(dir).IgnoreError();
  if (absl::StatusOr<Json> json = ParseJson(bytes); json.ok()) {
    DumpJson(*json);
  }
}

}  // namespace
}  // namespace ponder

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ponder::ReadAll(absl::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
