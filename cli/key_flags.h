// --curve_key, --authorized_keys, --learner_key and --insecure: the CURVE
// keys `ponder learner`, `actor` and `probe` secure their socket with
// (docs/security.md). Defined once here because a flag name can only be
// defined once per binary; each command lists the ones it reads.
//
//   PONDER_ASSIGN_OR_RETURN(SocketSecurity security,
//                           LearnerSecurityFromFlags(bind));  // learner
//   PONDER_ASSIGN_OR_RETURN(SocketSecurity security,
//                           PeerSecurityFromFlags());         // actor, probe
#ifndef PONDER_CLI_KEY_FLAGS_H_
#define PONDER_CLI_KEY_FLAGS_H_

#include <string>

#include "absl/status/statusor.h"
#include "transport/socket.h"

namespace ponder::cli {

// --curve_key with --authorized_keys, or no keys. Without keys, binding an
// endpoint other hosts can reach is refused unless --insecure, with an
// error saying how to make keys. Errors are usage errors (exit 2).
absl::StatusOr<SocketSecurity> LearnerSecurityFromFlags(
    const std::string& bind);

// --curve_key with --learner_key, or no keys.
absl::StatusOr<SocketSecurity> PeerSecurityFromFlags();

// Appended to "no learner answered": a refused peer only sees silence, so
// this names the keys that may be wrong or missing.
std::string UnansweredHint(const SocketSecurity& security);

}  // namespace ponder::cli

#endif  // PONDER_CLI_KEY_FLAGS_H_
