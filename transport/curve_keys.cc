#include "transport/curve_keys.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zmq.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/file_util.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

constexpr size_t kZ85KeyLength = 40;

absl::Status ErrnoError(absl::string_view what, const std::string& path) {
  return absl::FailedPreconditionError(
      absl::StrCat("cannot ", what, " ", path, ": ", std::strerror(errno)));
}

// Creates `path` with `mode` from the start (a secret key is never readable
// by others, not even briefly) and never over an existing file.
absl::Status WriteNewFile(const std::string& path, const std::string& text,
                          mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, mode);
  if (fd < 0) {
    return ErrnoError("create", path);
  }
  // The umask may have narrowed `mode`; a .pub file must stay readable.
  const bool written = ::write(fd, text.data(), text.size()) ==
                           static_cast<ssize_t>(text.size()) &&
                       ::fchmod(fd, mode) == 0 && ::fsync(fd) == 0;
  const int write_errno = errno;
  ::close(fd);
  if (!written) {
    errno = write_errno;
    return ErrnoError("write", path);
  }
  return absl::OkStatus();
}

// "0644".
std::string ModeText(mode_t mode) {
  return absl::StrFormat("%04o", mode & 07777);
}

// Refused, as ssh refuses them, if users other than the owner may change
// `path` (a directory or a file): they could put in a key of their own.
// `what` names it ("the authorized keys directory").
absl::Status CheckNotWritableByOthers(const std::string& path,
                                      absl::string_view what) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) return ErrnoError("read", path);
  if ((info.st_mode & (S_IWGRP | S_IWOTH)) == 0) return absl::OkStatus();
  return absl::FailedPreconditionError(absl::StrCat(
      what, " ", path, " has mode ", ModeText(info.st_mode),
      ": other users could put their own keys there; restrict it with "
      "`chmod go-w ",
      path, "`"));
}

absl::StatusOr<std::string> ReadKeyText(const std::string& path,
                                        absl::string_view kind) {
  absl::StatusOr<std::string> text = ReadFile(path);
  if (!text.ok()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "cannot read the ", kind, " key file ", path, ": ",
        text.status().message(), " (`ponder keygen` writes key files)"));
  }
  const std::string key(absl::StripAsciiWhitespace(*text));
  if (!IsCurveKey(key)) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, " is not a ", kind,
        " key file: it must hold one Z85 CURVE key (40 characters) as "
        "`ponder keygen` writes it"));
  }
  return key;
}

}  // namespace

absl::Status CheckCurveAvailable() {
  if (zmq_has("curve") == 0) {
    return absl::FailedPreconditionError(
        "this libzmq was built without CURVE security; install a libzmq "
        "with libsodium (Debian's libzmq5 has it)");
  }
  return absl::OkStatus();
}

bool IsCurveKey(absl::string_view text) {
  if (text.size() != kZ85KeyLength) return false;
  const std::string terminated(text);
  uint8_t bytes[32];
  return zmq_z85_decode(bytes, terminated.c_str()) != nullptr;
}

absl::StatusOr<CurveKeyPair> GenerateCurveKeyPair() {
  PONDER_RETURN_IF_ERROR(CheckCurveAvailable());
  char public_key[kZ85KeyLength + 1];
  char secret_key[kZ85KeyLength + 1];
  if (zmq_curve_keypair(public_key, secret_key) != 0) {
    return absl::InternalError(absl::StrCat("cannot generate a CURVE key: ",
                                            zmq_strerror(zmq_errno())));
  }
  return CurveKeyPair{public_key, secret_key};
}

absl::Status WriteCurveKeyPair(const CurveKeyPair& pair, const std::string& dir,
                               const std::string& name) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot create ", dir, ": ", error.message()));
  }
  const std::string base = absl::StrCat(dir, "/", name);
  // Checked first so that a refusal leaves no half-written pair.
  for (const char* suffix : {".key", ".pub"}) {
    if (std::filesystem::exists(base + suffix, error)) {
      return absl::AlreadyExistsError(
          absl::StrCat(base, suffix,
                       " exists; remove it first to replace the key (peers "
                       "holding the old key are then locked out)"));
    }
  }
  PONDER_RETURN_IF_ERROR(
      WriteNewFile(base + ".key", pair.secret_key + "\n", 0600));
  return WriteNewFile(base + ".pub", pair.public_key + "\n", 0644);
}

absl::StatusOr<CurveKeyPair> ReadCurveSecretKey(const std::string& path) {
  PONDER_RETURN_IF_ERROR(CheckCurveAvailable());
  // Owner-only, but for the group read a Kubernetes Secret with fsGroup
  // arrives with (0440).
  struct stat info;
  if (::stat(path.c_str(), &info) == 0 &&
      (info.st_mode & (S_IWGRP | S_IXGRP | S_IRWXO)) != 0) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the secret key file ", path, " has mode ", ModeText(info.st_mode),
        ": it is readable by other users, or others may change it; restrict "
        "it with `chmod 600 ",
        path, "` (or 0400/0440 in a Kubernetes Secret's defaultMode)"));
  }
  CurveKeyPair pair;
  PONDER_ASSIGN_OR_RETURN(pair.secret_key, ReadKeyText(path, "secret"));
  char public_key[kZ85KeyLength + 1];
  if (zmq_curve_public(public_key, pair.secret_key.c_str()) != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, " holds no usable CURVE secret key"));
  }
  pair.public_key = public_key;
  return pair;
}

absl::StatusOr<std::string> ReadCurvePublicKey(const std::string& path) {
  return ReadKeyText(path, "public");
}

absl::StatusOr<std::vector<std::string>> ReadAuthorizedKeys(
    const std::string& dir) {
  PONDER_RETURN_IF_ERROR(
      CheckNotWritableByOthers(dir, "the authorized keys directory"));
  std::error_code error;
  std::filesystem::directory_iterator entries(dir, error);
  if (error) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot read the authorized keys directory ", dir, ": ",
                     error.message()));
  }
  std::vector<std::string> keys;
  for (const std::filesystem::directory_entry& entry : entries) {
    const std::string file = entry.path().filename().string();
    if (file.front() == '.' || !absl::EndsWith(file, ".pub") ||
        !entry.is_regular_file(error)) {
      continue;
    }
    PONDER_RETURN_IF_ERROR(CheckNotWritableByOthers(entry.path().string(),
                                                    "the authorized key file"));
    PONDER_ASSIGN_OR_RETURN(std::string key,
                            ReadCurvePublicKey(entry.path().string()));
    keys.push_back(std::move(key));
  }
  if (keys.empty()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the authorized keys directory ", dir,
        " has no *.pub files: no peer could connect (copy the peers' "
        "public keys, made by `ponder keygen`, there)"));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

}  // namespace ponder
