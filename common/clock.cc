#include "common/clock.h"

#include <time.h>

namespace ponder {
namespace {

double ReadClock(clockid_t id) {
  timespec ts;
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) +
         1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

double MonotonicSeconds() { return ReadClock(CLOCK_MONOTONIC); }
double ThreadCpuSeconds() { return ReadClock(CLOCK_THREAD_CPUTIME_ID); }

double RealClock::WallSeconds() const { return MonotonicSeconds(); }
double RealClock::CpuSeconds() const {
  return ReadClock(CLOCK_PROCESS_CPUTIME_ID);
}

RealClock* RealClock::Get() {
  static RealClock* clock = new RealClock();
  return clock;
}

}  // namespace ponder
