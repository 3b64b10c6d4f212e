// Playout-cap randomisation (KataGo, Wu 2019): most steps search cheaply and
// train only the value; a random share searches fully and trains the policy.
//
// Each step is a full search of n_full traces with probability p (policy
// weight 1, value weight 1) or else a cheap one of n_cheap traces (policy
// weight 0, value weight `cheap_value_weight`). Given the target mean n_bar
// and cheap_ratio = n_cheap / n_full (KataGo's 100 / 600):
//   n_cheap = max(1, round(cheap_ratio * n_bar / (p + (1 - p) cheap_ratio)))
//   n_full  = (n_bar - (1 - p) n_cheap) / p, rounded stochastically,
// so the mean traces per step is n_bar exactly in expectation whatever the
// rounding of n_cheap.
//
//   PONDER_ASSIGN_OR_RETURN(std::unique_ptr<PlayoutCapBudget> pcr,
//                           PlayoutCapBudget::Create(PcrOptions(), 16));
//   pcr->StartEpisode(seed);
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, pcr->PlanStep(context, &search));
//
// The draws come only from the seed of StartEpisode, so the rule keeps no
// state across episodes (State() is empty).
#ifndef PONDER_PLANNING_PLAYOUT_CAP_H_
#define PONDER_PLANNING_PLAYOUT_CAP_H_

#include <cstdint>
#include <memory>
#include <random>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "planning/planning_budget.h"
#include "planning/planning_options.h"

namespace ponder {

class PlayoutCapBudget final : public PlanningBudget {
 public:
  // Invalid options or n_bar < 1 are InvalidArgument naming the setting.
  static absl::StatusOr<std::unique_ptr<PlayoutCapBudget>> Create(
      const PcrOptions& options, int n_bar);

  void StartEpisode(uint64_t seed) override { rng_.seed(seed); }
  absl::StatusOr<StepPlan> PlanStep(const BudgetContext& context,
                                    RootSearch* search) override;

  int cheap_traces() const { return n_cheap_; }
  // n_full before its stochastic rounding.
  double full_traces() const { return n_full_; }

 private:
  PlayoutCapBudget(const PcrOptions& options, int n_bar);

  PcrOptions options_;
  int n_cheap_;
  double n_full_;
  std::mt19937_64 rng_;
};

}  // namespace ponder

#endif  // PONDER_PLANNING_PLAYOUT_CAP_H_
