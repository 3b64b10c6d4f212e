#include "common/file_limit.h"

#include <sys/resource.h>

#include <algorithm>
#include <climits>
#include <fstream>

namespace ponder {
namespace {

// What the kernel lets one process open (fs.nr_open), for an unlimited hard
// limit; Linux's default if it cannot be read.
rlim_t KernelMostFiles() {
  std::ifstream nr_open("/proc/sys/fs/nr_open");
  rlim_t most = 0;
  if (nr_open >> most && most > 0) return most;
  return 1 << 20;
}

}  // namespace

int RaiseOpenFileLimit() {
  struct rlimit limit;
  if (getrlimit(RLIMIT_NOFILE, &limit) != 0) return OpenFileLimit();
  const rlim_t wanted =
      limit.rlim_max == RLIM_INFINITY ? KernelMostFiles() : limit.rlim_max;
  if (limit.rlim_cur == RLIM_INFINITY || limit.rlim_cur >= wanted) {
    return OpenFileLimit();
  }
  limit.rlim_cur = wanted;
  setrlimit(RLIMIT_NOFILE, &limit);  // if refused, the old limit stays
  return OpenFileLimit();
}

int OpenFileLimit() {
  struct rlimit limit;
  if (getrlimit(RLIMIT_NOFILE, &limit) != 0) return 1024;
  if (limit.rlim_cur == RLIM_INFINITY) return INT_MAX;
  return static_cast<int>(std::min<rlim_t>(limit.rlim_cur, INT_MAX));
}

}  // namespace ponder
