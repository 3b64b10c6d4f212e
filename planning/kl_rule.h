// `--planning=kl`: stop searching when the root's visits stop moving,
// paced so that the run spends n_mcts traces per step on average.
//
// A step runs 1 trace, then chunks of |A|; after each chunk it compares the
// root's visit distribution with the one before the chunk and stops once
// KL(old || new) / (traces in the chunk) is below the threshold (Leela Chess
// Zero's KL-gain stopper), so the minimum is |A| + 1 traces. A step may run
// at most n_mcts plus the bank, the traces earlier steps saved by stopping
// below n_mcts; the bank holds at most bank_share * n_mcts, so no step runs
// more than MaxTraces and the run's
// mean never exceeds n_mcts. After each step the log threshold moves by
// pace * (traces - n_mcts) / n_mcts (clamped to [kMinLogThreshold, 0]): steps
// above n_mcts make the next ones stop sooner, steps below let them run
// longer, so the mean settles at n_mcts with little left unspent.
//
//   KlRule rule(/*n_mcts=*/16, options);  // options.kl_threshold, ...
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, rule.PlanStep(context, &search));
//
// State() is {log threshold, bank}.
#ifndef PONDER_PLANNING_KL_RULE_H_
#define PONDER_PLANNING_KL_RULE_H_

#include <vector>

#include "planning/planning_options.h"
#include "planning/planning_rule.h"
#include "planning/rule_registration.h"

namespace ponder {

class KlRule final : public PlanningRule {
 public:
  static const RuleRegistration& Registration();

  // The lowest log threshold: below it no step of any real search stops
  // early, so the pace has nothing left to gain.
  static constexpr double kMinLogThreshold = -40.0;

  KlRule(int n_mcts, const PlanningOptions& options);

  // (1 + kl_bank) * n_mcts, rounded down.
  static int MaxTraces(const PlanningOptions& options, int n_mcts);

  absl::StatusOr<StepPlan> PlanStep(const StepContext& context,
                                    RootSearch* search) override;
  std::vector<double> State() const override;
  absl::Status Restore(absl::Span<const double> state) override;

 private:
  int n_mcts_;
  double pace_;
  double bank_cap_;
  int max_traces_;
  double log_threshold_;
  double bank_ = 0.0;
  std::vector<double> old_visits_, new_visits_;
};

// KL(old || new) of two visit-count vectors, each normalised to a
// distribution; actions `old` never visited contribute nothing.
double VisitKl(absl::Span<const double> old_visits,
               absl::Span<const double> new_visits);

}  // namespace ponder

#endif  // PONDER_PLANNING_KL_RULE_H_
