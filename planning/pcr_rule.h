// Playout-cap randomisation (KataGo, Wu 2019): most steps search cheaply and
// train only the value; a random share searches fully and trains the policy.
//
// Each step is a full search of n_full traces with probability p (policy
// weight 1, value weight 1) or else a cheap one of n_cheap traces (policy
// weight 0, value weight `cheap_value_weight`). Given the target mean n_mcts
// and cheap_ratio = n_cheap / n_full (KataGo's 100 / 600):
//   n_cheap = max(1, round(cheap_ratio * n_mcts / (p + (1 - p) cheap_ratio)))
//   n_full  = (n_mcts - (1 - p) n_cheap) / p, rounded stochastically,
// so the mean traces per step is n_mcts exactly in expectation whatever the
// rounding of n_cheap.
//
//   PcrRule pcr(PcrOptions(), /*n_mcts=*/16);
//   pcr.StartEpisode(seed);
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, pcr.PlanStep(context, &search));
//
// Options: --pcr_full_probability (p, in (0, 1]), --pcr_cheap_ratio (in
// (0, 1]) and --pcr_cheap_value_weight (in [0, 1]). The draws come only from
// the seed of StartEpisode, so the rule keeps no state across episodes
// (State() is empty).
#ifndef PONDER_PLANNING_PCR_RULE_H_
#define PONDER_PLANNING_PCR_RULE_H_

#include <cstdint>
#include <memory>
#include <random>

#include "absl/status/statusor.h"
#include "planning/planning_options.h"
#include "planning/planning_rule.h"
#include "planning/rule_registration.h"

namespace ponder {

class PcrRule final : public PlanningRule {
 public:
  static const RuleRegistration& Registration();

  // `options` in their registered ranges, n_mcts >= 1.
  PcrRule(const PcrOptions& options, int n_mcts);

  void StartEpisode(uint64_t seed) override { rng_.seed(seed); }
  absl::StatusOr<StepPlan> PlanStep(const StepContext& context,
                                    RootSearch* search) override;

  int cheap_traces() const { return n_cheap_; }
  // n_full before its stochastic rounding.
  double full_traces() const { return n_full_; }

 private:
  PcrOptions options_;
  int n_cheap_;
  double n_full_;
  std::mt19937_64 rng_;
};

}  // namespace ponder

#endif  // PONDER_PLANNING_PCR_RULE_H_
