// Ctrl-C and SIGTERM for the commands that supervise child processes.
//
//   InstallInterruptHandler();
//   while (!InterruptRequested()) { ... poll children ... }
//   // then stop the children in the order that keeps their records
//
// The handler only records that a signal arrived; the supervisor's poll loop
// decides what to do. Children started with ChildProcess run in their own
// process groups, so the terminal's Ctrl-C reaches only the supervisor.
#ifndef PONDER_COMMON_INTERRUPT_H_
#define PONDER_COMMON_INTERRUPT_H_

namespace ponder {

// Catches SIGINT and SIGTERM for the rest of the process's life.
void InstallInterruptHandler();

// Whether SIGINT or SIGTERM arrived since InstallInterruptHandler().
bool InterruptRequested();

}  // namespace ponder

#endif  // PONDER_COMMON_INTERRUPT_H_
