// `ponder probe`: asks a learner for its state (health checks in compose and
// Kubernetes). Exits 0 and prints the state if the learner at --connect
// answers a ping within --timeout, 1 otherwise. A learner with CURVE keys
// answers only a probe with --curve_key and --learner_key.
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "cli/connect_flag.h"
#include "cli/key_flags.h"
#include "cli/subcommand.h"
#include "common/clock.h"
#include "proto/ponder.pb.h"
#include "rundir/records.h"
#include "transport/convert.h"
#include "transport/socket.h"

ABSL_FLAG(absl::Duration, timeout, absl::Seconds(2),
          "How long to wait for the learner's answer.");

namespace ponder::cli {
namespace {

// A Pong is small; anything larger is not an answer to a probe.
constexpr size_t kMaxAnswerBytes = 64 * 1024;

int RunProbeMain(const std::vector<char*>& args) {
  absl::StatusOr<std::string> endpoint = ConnectEndpointFromFlag();
  absl::StatusOr<SocketSecurity> security = PeerSecurityFromFlags();
  const absl::Status valid =
      !args.empty()    ? absl::InvalidArgumentError("takes no arguments")
      : !endpoint.ok() ? endpoint.status()
                       : security.status();
  if (!valid.ok()) {
    std::fprintf(stderr, "ponder probe: %s\n",
                 std::string(valid.message()).c_str());
    return 2;
  }
  const double timeout = absl::ToDoubleSeconds(absl::GetFlag(FLAGS_timeout));
  std::random_device entropy;
  const uint64_t nonce = static_cast<uint64_t>(entropy()) << 32 | entropy();
  absl::StatusOr<std::unique_ptr<Socket>> socket = Socket::Connect(
      *endpoint, absl::StrCat("probe/", nonce), kMaxAnswerBytes, *security);
  absl::Status status = socket.status();
  if (status.ok()) {
    status = (*socket)->Send(MakeEnvelope(
        [&](proto::Envelope* e) { e->mutable_ping()->set_nonce(nonce); }));
  }
  const double give_up = RealClock::Get()->WallSeconds() + timeout;
  while (status.ok()) {
    const double left = give_up - RealClock::Get()->WallSeconds();
    if (left <= 0) break;
    absl::StatusOr<std::optional<RawMessage>> message =
        (*socket)->Receive(left);
    status = message.status();
    if (!status.ok() || !message->has_value()) break;
    proto::Envelope envelope;
    if (!envelope.ParseFromString((*message)->payload) ||
        !envelope.has_pong() || envelope.pong().nonce() != nonce) {
      continue;
    }
    const proto::Pong& pong = envelope.pong();
    std::printf(
        "learner at %s: %s, %d/%d actors, %.1f/%.0f s, weights version %llu, "
        "%lld episodes\n",
        endpoint->c_str(), RunStateName(pong.state()), pong.actors_joined(),
        pong.actors_expected(), pong.time_s(), pong.budget_s(),
        static_cast<unsigned long long>(pong.weights_version()),
        static_cast<long long>(pong.episodes()));
    return 0;
  }
  if (status.ok() && socket.ok()) status = (*socket)->Refusal();
  std::fprintf(stderr,
               "ponder probe: no learner answered at %s within %g s%s\n",
               endpoint->c_str(), timeout,
               status.ok() ? UnansweredHint(*security).c_str()
                           : absl::StrCat(" (", status.message(), ")").c_str());
  return 1;
}

}  // namespace

extern const Subcommand kProbeCommand;
const Subcommand kProbeCommand = {
    "probe",
    "exit 0 if the learner at --connect answers a ping (health checks)",
    {"connect", "timeout", "curve_key", "learner_key"},
    &RunProbeMain,
};

}  // namespace ponder::cli
