#include "common/file_util.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace ponder {
namespace {

absl::Status SystemError(absl::string_view action, const std::string& path) {
  const int error = errno;
  const std::string message =
      absl::StrCat("cannot ", action, " ", path, ": ", std::strerror(error));
  return error == ENOENT ? absl::NotFoundError(message)
                         : absl::InternalError(message);
}

// Writes all of `contents`, retrying short writes and interrupted calls.
bool WriteAll(int fd, absl::string_view contents) {
  while (!contents.empty()) {
    const ssize_t written = ::write(fd, contents.data(), contents.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    contents.remove_prefix(static_cast<size_t>(written));
  }
  return true;
}

}  // namespace

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return SystemError("open", path);
  absl::StatusOr<std::string> contents = ReadOpenFile(fd, path);
  ::close(fd);
  return contents;
}

absl::StatusOr<std::string> ReadOpenFile(int fd, const std::string& path) {
  std::string contents;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      return SystemError("read", path);
    }
    contents.append(buffer, static_cast<size_t>(n));
  }
  return contents;
}

absl::Status WriteFileAtomically(const std::string& path,
                                 absl::string_view contents) {
  const size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  const std::string name =
      slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string tmp_name = name + ".tmp";
  const std::string tmp = path + ".tmp";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) return SystemError("open the folder of", path);
  // A leftover of a crash, or a link someone planted: removed, not followed.
  ::unlinkat(dir, tmp_name.c_str(), 0);
  const int fd =
      ::openat(dir, tmp_name.c_str(),
               O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    absl::Status status = SystemError("create", tmp);
    ::close(dir);
    return status;
  }
  absl::Status status = absl::OkStatus();
  if (!WriteAll(fd, contents) || ::fsync(fd) != 0) {
    status = SystemError("write", tmp);
    ::close(fd);
  } else if (::close(fd) != 0) {
    status = SystemError("close", tmp);
  } else if (::renameat(dir, tmp_name.c_str(), dir, name.c_str()) != 0) {
    status = SystemError("rename onto", path);
  }
  if (!status.ok()) ::unlinkat(dir, tmp_name.c_str(), 0);
  ::close(dir);
  return status;
}

}  // namespace ponder
