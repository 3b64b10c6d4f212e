#include "actor/actor_process.h"

#include <unistd.h>

#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "actor/actor_session.h"
#include "actor/slot_player_factory.h"
#include "common/clock.h"
#include "common/status_macros.h"
#include "transport/socket.h"
#include "transport/wire_shape.h"

namespace ponder {

std::string DefaultActorName() {
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  return absl::StrCat(host[0] ? host : "actor", "-", getpid());
}

absl::Status RunActor(const ExperimentConfig& config,
                      const ActorOptions& options,
                      absl::FunctionRef<bool()> interrupted) {
  ActorOptions named = options;
  if (named.name.empty()) named.name = DefaultActorName();
  ActorParts parts;
  parts.clock = RealClock::Get();
  PONDER_ASSIGN_OR_RETURN(parts.shape, WireShape::For(config));
  PONDER_ASSIGN_OR_RETURN(SlotPlayerFactory players,
                          SlotPlayerFactory::Create(config, parts.clock));
  parts.players = &players;
  std::random_device entropy;
  const std::string identity = absl::StrCat(
      named.name, "/",
      absl::Hex(static_cast<uint64_t>(entropy()) << 32 | entropy()));
  PONDER_ASSIGN_OR_RETURN(
      std::unique_ptr<Socket> socket,
      Socket::Connect(named.connect, identity, parts.shape.socket_max_bytes,
                      named.security));
  parts.socket = socket.get();
  ActorSession session(config, named, parts, interrupted);
  return session.Run();
}

}  // namespace ponder
