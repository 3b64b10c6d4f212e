// One training target produced by the search at one real step.
//
// Actors produce samples; the learner stores them in its replay buffer and
// trains on them. Nothing else flows from actor to learner.
#ifndef PONDER_COMMON_SAMPLE_H_
#define PONDER_COMMON_SAMPLE_H_

#include <vector>

namespace ponder {

struct Sample {
  std::vector<float> observation;  // the real state's observation
  std::vector<float> policy;       // root pi(a) = n(a)^(1/T) / sum
  float value = 0.0f;              // root V_hat = sum_a n(a)/N * Q(a)
  // The weights of its policy and value terms in the loss; a planning rule
  // sets them (planning/planning_budget.h StepPlan).
  float policy_weight = 1.0f;
  float value_weight = 1.0f;
};

}  // namespace ponder

#endif  // PONDER_COMMON_SAMPLE_H_
