// Whether this test build runs under AddressSanitizer, and how long a real
// process may then take.
//
// Sanitizer builds run real learners and actors several times slower, and
// much slower again on a loaded 2-core machine. Deadlines that only guard
// against a hang (how long to wait for a process before calling it stuck)
// are multiplied by kHangGuardScale; no assertion is ever about speed.
//
//   child.WaitFor(60 * kHangGuardScale);
#ifndef PONDER_TESTS_TESTING_SANITIZERS_H_
#define PONDER_TESTS_TESTING_SANITIZERS_H_

namespace ponder {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAsan = true;
#elif defined(__has_feature)
inline constexpr bool kAsan = __has_feature(address_sanitizer);
#else
inline constexpr bool kAsan = false;
#endif

inline constexpr double kHangGuardScale = kAsan ? 10.0 : 1.0;

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_SANITIZERS_H_
