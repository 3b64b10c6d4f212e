// ZeroMQ CURVE key pairs and the files that hold them, for authenticating
// the learner's peers (docs/security.md).
//
// A key file holds one Z85 key (40 characters) on one line: NAME.key the
// secret key (mode 0600; one that others may read or its group may change
// is refused), NAME.pub the public key. The learner authorizes the clients
// whose public keys are the *.pub files of one directory, so adding a peer
// is copying its .pub file there; that directory and its files must not be
// writable by group or others (refused, naming the path and its mode, as
// ssh refuses them).
//
//   PONDER_ASSIGN_OR_RETURN(CurveKeyPair pair, GenerateCurveKeyPair());
//   PONDER_RETURN_IF_ERROR(WriteCurveKeyPair(pair, "keys", "actor"));
//   PONDER_ASSIGN_OR_RETURN(CurveKeyPair mine,
//                           ReadCurveSecretKey("keys/actor.key"));
//   PONDER_ASSIGN_OR_RETURN(std::string learner,
//                           ReadCurvePublicKey("keys/learner.pub"));
//   PONDER_ASSIGN_OR_RETURN(std::vector<std::string> clients,
//                           ReadAuthorizedKeys("keys/clients"));
#ifndef PONDER_TRANSPORT_CURVE_KEYS_H_
#define PONDER_TRANSPORT_CURVE_KEYS_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ponder {

// Both keys as Z85 text.
struct CurveKeyPair {
  std::string public_key;
  std::string secret_key;
};

// FailedPrecondition if this libzmq was built without CURVE.
absl::Status CheckCurveAvailable();

absl::StatusOr<CurveKeyPair> GenerateCurveKeyPair();

// Writes DIR/NAME.key (0600) and DIR/NAME.pub, creating DIR; refuses to
// replace an existing key file, which could lock out peers holding the old
// key.
absl::Status WriteCurveKeyPair(const CurveKeyPair& pair, const std::string& dir,
                               const std::string& name);

// A secret key file, with the public key derived from it. Refused, with the
// path and the reason, if missing, malformed, readable by others, or
// writable or executable by its group (group read is how a Kubernetes
// Secret with fsGroup arrives).
absl::StatusOr<CurveKeyPair> ReadCurveSecretKey(const std::string& path);

// A public key file (Z85 text).
absl::StatusOr<std::string> ReadCurvePublicKey(const std::string& path);

// The public keys in the *.pub files of `dir` (others, such as Kubernetes'
// hidden ..data entries, are ignored), sorted; an error if there are none,
// one is malformed, or group or others may write `dir` or one of them.
absl::StatusOr<std::vector<std::string>> ReadAuthorizedKeys(
    const std::string& dir);

// True if `text` is a Z85-encoded 32-byte key.
bool IsCurveKey(absl::string_view text);

}  // namespace ponder

#endif  // PONDER_TRANSPORT_CURVE_KEYS_H_
