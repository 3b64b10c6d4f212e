// Random 64-bit identities, never 0 (which stands for "none"): a learner
// process's run id on the wire (proto/ponder.proto) and a run directory's
// own (config.json, rundir/records.h). From the system's entropy source, so
// two processes started together never share one.
//
//   const uint64_t id = RandomId();
#ifndef PONDER_COMMON_RANDOM_ID_H_
#define PONDER_COMMON_RANDOM_ID_H_

#include <cstdint>
#include <random>

namespace ponder {

inline uint64_t RandomId() {
  std::random_device entropy;
  uint64_t id = 0;
  while (id == 0) id = static_cast<uint64_t>(entropy()) << 32 | entropy();
  return id;
}

}  // namespace ponder

#endif  // PONDER_COMMON_RANDOM_ID_H_
