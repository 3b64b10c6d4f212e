// Time sources for budgets, deadlines and the time ledger.
//
// Everything time-dependent takes a `Clock*` so tests can drive it with a
// `SimulatedClock` instead of sleeping:
//
//   SimulatedClock clock;
//   Deadline deadline = Deadline::In(&clock, 5.0);  // budget/deadline.h
//   clock.AdvanceWall(6.0);
//   EXPECT_TRUE(deadline.Passed());
//
// Code that only measures real elapsed time (timeouts, progress lines) reads
// MonotonicSeconds(), the one reading of the monotonic clock the rest of the
// tree uses:
//
//   const double give_up = MonotonicSeconds() + timeout_s;
//   while (MonotonicSeconds() < give_up) { ... }
#ifndef PONDER_COMMON_CLOCK_H_
#define PONDER_COMMON_CLOCK_H_

#include <atomic>

namespace ponder {

// Seconds on CLOCK_MONOTONIC since an arbitrary origin: never jumps with the
// time of day, so differences are elapsed real time.
double MonotonicSeconds();

// CPU time consumed by the calling thread in seconds (benchmarks on a shared
// machine, where wall time would count other processes' slices).
double ThreadCpuSeconds();

class Clock {
 public:
  virtual ~Clock() = default;
  // Monotonic wall time in seconds since an arbitrary origin.
  virtual double WallSeconds() const = 0;
  // CPU time consumed by this process (all threads) in seconds.
  virtual double CpuSeconds() const = 0;
};

// The process's real clocks: MonotonicSeconds() and CLOCK_PROCESS_CPUTIME_ID.
class RealClock final : public Clock {
 public:
  double WallSeconds() const override;
  double CpuSeconds() const override;
  // A process-wide instance.
  static RealClock* Get();
};

// A clock that only moves when told to. A test may move it while the code
// under test reads it on another thread.
class SimulatedClock final : public Clock {
 public:
  double WallSeconds() const override { return wall_.load(); }
  double CpuSeconds() const override { return cpu_.load(); }
  void AdvanceWall(double seconds) { Add(seconds, &wall_); }
  void AdvanceCpu(double seconds) { Add(seconds, &cpu_); }
  // Advances both, as a busy single-threaded process would.
  void Advance(double seconds) {
    AdvanceWall(seconds);
    AdvanceCpu(seconds);
  }

 private:
  static void Add(double seconds, std::atomic<double>* reading) {
    double before = reading->load();
    while (!reading->compare_exchange_weak(before, before + seconds)) {
    }
  }

  std::atomic<double> wall_{0.0};
  std::atomic<double> cpu_{0.0};
};

}  // namespace ponder

#endif  // PONDER_COMMON_CLOCK_H_
