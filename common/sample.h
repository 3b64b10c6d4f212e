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
  // Loss weights in [0, 1] of the policy and value terms (net/gradients.h):
  // a planning rule may train only part of a step (planning/planning_rule.h
  // StepPlan); 1 is the paper's.
  float policy_weight = 1.0f;
  float value_weight = 1.0f;
};

}  // namespace ponder

#endif  // PONDER_COMMON_SAMPLE_H_
