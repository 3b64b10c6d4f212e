// libFuzzer target: a checkpoint file (net/checkpoint.h) as the learner
// loads it, through Trainer::LoadCheckpoint (net/trainer.h) into a fresh
// network of the seed corpus's shape. Each input is read twice: as it is,
// and with its last 8 bytes replaced by the right checksum, so that
// mutations also reach the header and Adam-state checks behind the
// checksum. Any input must load or give an error: a crash or a sanitizer
// report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "absl/strings/string_view.h"
#include "common/checksum.h"
#include "fuzz/fuzz_configs.h"
#include "fuzz/fuzz_files.h"
#include "net/network.h"
#include "net/trainer.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

const NetworkOptions& Shape() {
  static const NetworkOptions* shape = [] {
    absl::StatusOr<WireShape> wire = WireShape::For(FuzzConfigs().front());
    if (!wire.ok()) std::abort();
    return new NetworkOptions(wire->network);
  }();
  return *shape;
}

void Load(const std::string& bytes) {
  static const std::string path = FuzzTmpDir() + "/checkpoint.bin";
  OverwriteFile(path, bytes);
  absl::StatusOr<PolicyValueNetwork> network =
      PolicyValueNetwork::Create(Shape(), /*seed=*/1);
  if (!network.ok()) std::abort();
  Trainer trainer(TrainerOptions(), &*network);
  trainer.LoadCheckpoint(path).IgnoreError();
}

void LoadBothWays(absl::string_view input) {
  std::string bytes(input);
  Load(bytes);
  if (bytes.size() < sizeof(uint64_t)) return;
  const size_t body = bytes.size() - sizeof(uint64_t);
  const uint64_t checksum = Checksum64(absl::string_view(bytes.data(), body));
  std::memcpy(bytes.data() + body, &checksum, sizeof(checksum));
  Load(bytes);
}

}  // namespace
}  // namespace ponder

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ponder::LoadBothWays(
      absl::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
