#include "cli/key_flags.h"

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/log.h"
#include "common/status_macros.h"
#include "transport/curve_keys.h"

ABSL_FLAG(std::string, curve_key, "",
          "This process's CURVE secret key file (NAME.key from `ponder "
          "keygen`; mode 0600). Learner: its own key, with "
          "--authorized_keys. Actor and probe: a key the learner authorizes, "
          "with --learner_key. With keys, traffic is encrypted and only "
          "authorized peers get in.");
ABSL_FLAG(std::string, authorized_keys, "",
          "Learner: a directory whose *.pub files are the public keys of the "
          "actors and probes it admits (with --curve_key).");
ABSL_FLAG(std::string, learner_key, "",
          "Actor and probe: the learner's public key file (NAME.pub from "
          "`ponder keygen`), with --curve_key.");
ABSL_FLAG(bool, insecure, false,
          "Learner: allow a --bind that other hosts can reach without CURVE "
          "keys, although anyone who reaches it can then join, read the "
          "weights and submit data.");

namespace ponder::cli {
namespace {

constexpr char kKeygenHint[] =
    "make keys with `ponder keygen --out=keys --name=learner` and `ponder "
    "keygen --out=keys/clients --name=actor`";

}  // namespace

absl::StatusOr<SocketSecurity> LearnerSecurityFromFlags(
    const std::string& bind) {
  const std::string key = absl::GetFlag(FLAGS_curve_key);
  const std::string authorized = absl::GetFlag(FLAGS_authorized_keys);
  const bool insecure = absl::GetFlag(FLAGS_insecure);
  SocketSecurity security;
  if (key.empty() != authorized.empty()) {
    return absl::InvalidArgumentError(
        "--curve_key and --authorized_keys go together: the learner's "
        "secret key and the directory of the peers' public keys");
  }
  if (!key.empty()) {
    if (insecure) {
      return absl::InvalidArgumentError(
          "--insecure contradicts --curve_key: drop one of them");
    }
    security.curve = true;
    PONDER_ASSIGN_OR_RETURN(security.own, ReadCurveSecretKey(key));
    PONDER_ASSIGN_OR_RETURN(security.authorized_keys,
                            ReadAuthorizedKeys(authorized));
    security.authorized_keys_dir = authorized;
    return security;
  }
  if (IsLocalEndpoint(bind)) return security;
  if (!insecure) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--bind=", bind,
        " can be reached from other hosts, and without CURVE keys anyone "
        "who reaches it can join, read the weights and forge data. Pass "
        "--curve_key and --authorized_keys (",
        kKeygenHint,
        "), bind a loopback address such as tcp://127.0.0.1:5555, or pass "
        "--insecure to accept the risk"));
  }
  Log("learner", absl::StrCat("--insecure: ", bind,
                              " accepts any peer, unauthenticated and "
                              "unencrypted"));
  return security;
}

absl::StatusOr<SocketSecurity> PeerSecurityFromFlags() {
  const std::string key = absl::GetFlag(FLAGS_curve_key);
  const std::string learner = absl::GetFlag(FLAGS_learner_key);
  SocketSecurity security;
  if (key.empty() != learner.empty()) {
    return absl::InvalidArgumentError(
        "--curve_key and --learner_key go together: this peer's secret key "
        "and the learner's public key");
  }
  if (key.empty()) return security;
  security.curve = true;
  PONDER_ASSIGN_OR_RETURN(security.own, ReadCurveSecretKey(key));
  PONDER_ASSIGN_OR_RETURN(security.learner_public_key,
                          ReadCurvePublicKey(learner));
  return security;
}

std::string UnansweredHint(const SocketSecurity& security) {
  return security.curve
             ? "; a learner that refuses this peer stays silent: check that "
               "the public key of --curve_key is in its --authorized_keys and "
               "that --learner_key is its public key"
             : "; a learner with CURVE keys stays silent to a peer without "
               "them: pass --curve_key and --learner_key";
}

}  // namespace ponder::cli
