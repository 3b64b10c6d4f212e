// libFuzzer target: every network message a learner or an actor receives
// goes through DecodeEnvelope (transport/validation.h). Each input is
// decoded for both receivers against each environment's wire shape; what
// passes is converted as its receiver would convert it. Any input must end
// in an envelope or an InvalidArgument error: a crash, a sanitizer report
// or another error is a finding. The learner's one other look at raw bytes,
// OtherProtocolRefusal, gets the input too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "absl/status/status.h"
#include "fuzz/fuzz_configs.h"
#include "google/protobuf/stubs/logging.h"
#include "learner/learner_messages.h"
#include "transport/convert.h"
#include "transport/validation.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

struct Shapes {
  std::vector<WireShape> shapes;
  std::vector<std::vector<Setting>> settings;  // what a learner agrees on
};

const Shapes& AllShapes() {
  static const Shapes* all = [] {
    auto* out = new Shapes;
    for (const ExperimentConfig& config : FuzzConfigs()) {
      absl::StatusOr<WireShape> shape = WireShape::For(config);
      if (!shape.ok()) std::abort();
      out->shapes.push_back(*shape);
      out->settings.push_back(config.AgreedSettings());
    }
    return out;
  }();
  return *all;
}

// What the learner does with a message that passed (learner/actor_admission.cc,
// learner/sample_intake.cc).
void AsLearner(const proto::Envelope& envelope,
               const std::vector<Setting>& agreed) {
  if (envelope.has_hello()) {
    FirstDifference(agreed, FromProto(envelope.hello().settings()));
  } else if (envelope.has_sample_batch()) {
    for (const proto::Sample& sample : envelope.sample_batch().samples()) {
      FromProto(sample);
    }
    FromProto(envelope.sample_batch().counts());
  } else if (envelope.has_ledger_report()) {
    FromProto(envelope.ledger_report().wall()).Total();
    FromProto(envelope.ledger_report().cpu()).Total();
    FromProto(envelope.ledger_report().counts());
  }
}

// What an actor does with one (actor/learner_link.cc).
void AsActor(const proto::Envelope& envelope) {
  if (envelope.has_weights()) {
    FromProto(envelope.weights());
  } else if (envelope.has_start()) {
    FromProto(envelope.start().budget_kind());
    FromProto(envelope.start().rates());
  } else if (envelope.has_welcome()) {
    FromProto(envelope.welcome().schedule());
  }
}

void DecodeEverywhere(absl::string_view bytes) {
  const Shapes& all = AllShapes();
  for (size_t i = 0; i < all.shapes.size(); ++i) {
    for (Receiver receiver : {Receiver::kLearner, Receiver::kActor}) {
      absl::StatusOr<proto::Envelope> envelope =
          DecodeEnvelope(bytes, all.shapes[i], receiver);
      if (!envelope.ok()) {
        if (!absl::IsInvalidArgument(envelope.status())) std::abort();
        continue;
      }
      receiver == Receiver::kLearner ? AsLearner(*envelope, all.settings[i])
                                     : AsActor(*envelope);
    }
  }
  OtherProtocolRefusal({.peer = "peer", .payload = std::string(bytes)});
}

}  // namespace
}  // namespace ponder

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  // Protobuf logs every string that is not UTF-8: most mutated Hellos.
  static google::protobuf::LogSilencer* quiet =
      new google::protobuf::LogSilencer;
  (void)quiet;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ponder::DecodeEverywhere(
      absl::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
