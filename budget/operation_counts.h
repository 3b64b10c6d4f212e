// Counts of the operations a process performed, the input of the modeled
// clock (common/cost_profile.h).
//
// Counts are exact integers, so charging them at a cost profile's rates
// gives the same modeled seconds on every machine, however loaded:
//
//   OperationCounts counts = player.counts();      // search and acting
//   counts.updates += report.updates;               // training
//   CategorySeconds modeled = rates.Charge(counts);
#ifndef PONDER_BUDGET_OPERATION_COUNTS_H_
#define PONDER_BUDGET_OPERATION_COUNTS_H_

#include <cstdint>

namespace ponder {

struct OperationCounts {
  // Planning.
  int64_t traces = 0;       // search traces run
  int64_t path_steps = 0;   // actions from the root, summed over the traces
  int64_t model_steps = 0;  // environment steps the search simulated
  int64_t evaluations = 0;  // network evaluations of one state
  // Acting.
  int64_t real_steps = 0;  // real environment steps
  int64_t episodes = 0;    // episodes started
  // Learning.
  int64_t updates = 0;         // minibatch updates
  int64_t update_samples = 0;  // samples in those minibatches
  int64_t training_calls = 0;  // calls into training (sync: 2 per episode)

  OperationCounts& operator+=(const OperationCounts& other) {
    return Combine(other, 1);
  }
  OperationCounts& operator-=(const OperationCounts& other) {
    return Combine(other, -1);
  }
  bool operator==(const OperationCounts&) const = default;

 private:
  OperationCounts& Combine(const OperationCounts& other, int64_t sign) {
    traces += sign * other.traces;
    path_steps += sign * other.path_steps;
    model_steps += sign * other.model_steps;
    evaluations += sign * other.evaluations;
    real_steps += sign * other.real_steps;
    episodes += sign * other.episodes;
    updates += sign * other.updates;
    update_samples += sign * other.update_samples;
    training_calls += sign * other.training_calls;
    return *this;
  }
};

}  // namespace ponder

#endif  // PONDER_BUDGET_OPERATION_COUNTS_H_
