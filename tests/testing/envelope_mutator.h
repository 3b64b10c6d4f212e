// Seeded mutations of valid envelopes: the hostile messages that
// tests/e2e/wire_flood_test.cc floods a learner with. The same seeds and
// seed give the same sequence of messages.
//
//   EnvelopeMutator mutator(valid.to_learner, {.seed = 1, .max_bytes = cap});
//   for (int i = 0; i < n; ++i) SendFrames(mutator.Next());
//
// A message is bit flips, a truncation, a splice or concatenation of two
// encodings, a field set to a hostile value (huge, NaN, infinite, negative,
// an unknown enum number, a long or non-UTF-8 string, many more or fewer
// repeated values), another protocol version, random bytes, or an unchanged
// seed; now and then several of these in a row, and now and then several
// frames where one is expected. No frame is longer than max_bytes, so a
// peer stays within the learner's socket limit (ZeroMQ would drop it).
#ifndef PONDER_TESTS_TESTING_ENVELOPE_MUTATOR_H_
#define PONDER_TESTS_TESTING_ENVELOPE_MUTATOR_H_

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "proto/ponder.pb.h"

namespace ponder {

struct MutatorOptions {
  uint64_t seed = 1;
  size_t max_bytes = 64 * 1024;  // per frame
};

class EnvelopeMutator {
 public:
  // `seeds` must not be empty.
  EnvelopeMutator(std::vector<proto::Envelope> seeds,
                  const MutatorOptions& options);

  // The frames of the next message: one, or now and then several.
  std::vector<std::string> Next();

 private:
  uint64_t Below(uint64_t n) { return rng_() % n; }
  const proto::Envelope& AnySeed() { return seeds_[Below(seeds_.size())]; }
  std::string Mutated();
  std::string MutateBytes(std::string bytes);
  // Sets one field somewhere in `envelope` to a hostile value.
  void MutateField(proto::Envelope* envelope);
  std::string RandomBytes(size_t count);

  std::vector<proto::Envelope> seeds_;
  MutatorOptions options_;
  std::mt19937_64 rng_;
};

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_ENVELOPE_MUTATOR_H_
