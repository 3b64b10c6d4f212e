// The process's open-file limit, raised as far as it may go: each peer's
// connection takes a descriptor, and a learner out of them cannot write its
// own files.
//
//   RaiseOpenFileLimit();                  // at the start of main
//   const int most = OpenFileLimit();      // what a connection cap sizes to
#ifndef PONDER_COMMON_FILE_LIMIT_H_
#define PONDER_COMMON_FILE_LIMIT_H_

namespace ponder {

// Raises the soft RLIMIT_NOFILE to the hard one (an unlimited hard limit to
// what the kernel allows a process); returns the soft limit now.
int RaiseOpenFileLimit();

// The soft RLIMIT_NOFILE now (capped to what an int holds).
int OpenFileLimit();

}  // namespace ponder

#endif  // PONDER_COMMON_FILE_LIMIT_H_
