// One valid message of every kind each side sends, built with the builders
// the actor and learner use, for an experiment's configuration: the seeds
// the fuzz corpus (fuzz/make_corpus.cc) and the hostile-peer flood
// (tests/e2e/wire_flood_test.cc) mutate.
//
//   PONDER_ASSIGN_OR_RETURN(ValidEnvelopes valid, MakeValidEnvelopes(config));
//   for (const proto::Envelope& e : valid.to_learner) Send(e);
//
// The samples come from a short real episode of config.env, so every
// environment's sizes are right; each envelope passes ValidateEnvelope
// (transport/validation.h) for its receiver, or MakeValidEnvelopes fails.
#ifndef PONDER_TESTS_TESTING_VALID_ENVELOPES_H_
#define PONDER_TESTS_TESTING_VALID_ENVELOPES_H_

#include <vector>

#include "absl/status/statusor.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"

namespace ponder {

struct ValidEnvelopes {
  // Hello, SampleBatch, WeightsAck, LedgerReport (periodic and final), Ping.
  std::vector<proto::Envelope> to_learner;
  // Welcome, Weights, Start (each budget kind), SampleAck, Stop, Refusal,
  // Pong.
  std::vector<proto::Envelope> to_actor;
};

absl::StatusOr<ValidEnvelopes> MakeValidEnvelopes(
    const ExperimentConfig& config);

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_VALID_ENVELOPES_H_
