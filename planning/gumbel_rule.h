// Gumbel root search (Danihelka et al. 2022, "Policy improvement by planning
// with Gumbel"): the root's actions are chosen by the rule, not by PUCT, and
// the step trains the completed-Q policy target instead of the visit counts.
//
// Per step, with logits l(a) = log prior(a) and Gumbel noise g(a):
//  1. k = min(considered_actions, |A|, n_mcts) actions are sampled without
//     replacement as the top k of g + l.
//  2. Sequential halving spends exactly n_mcts traces in ceil(log2 k) phases
//     (phase i gets floor((i+1) n_mcts / P) - floor(i n_mcts / P) of them):
//     a phase splits its traces evenly over the remaining actions through
//     RunThrough (the remainder one each to the best ranked), then keeps the
//     best ceil(half) by g + l + sigma(q_hat). Below the root every trace
//     selects by the search's ordinary PUCT rule.
//  3. The action is the best by that score among the remaining actions with
//     the most traces of this step (Mctx's rule: never an unvisited one).
//  4. The policy target is softmax(l + sigma(q_hat)) over all actions.
// sigma(q) = (c_visit + max_b N(b)) * c_scale * q, N counting the root's
// visits including those reused from the last step. q_hat is the completed
// Q rescaled by its spread, the max minus the min over all root actions, as
// Mctx's qtransform_completed_by_mix_value (to [0, 1]; 0 for all when they
// are equal within 1e-8). --gumbel_spread_floor = f > 0 divides by
// max(spread, f * the search's return scale) instead: with few actions
// (CartPole's 2) the root's own spread makes any difference of Q a full
// 0-to-1 one, the target one-hot and the action greedy on a few traces'
// noise; the floor keeps a difference that is small against the run's
// returns a small one (docs/adaptive_planning.md). An action without visits is
// completed with the paper's v_mix (Appendix D):
//   v_mix = (v + N / sum_{b: N(b)>0} pi(b) * sum_{a: N(a)>0} pi(a) q(a))
//           / (1 + N),  N = sum_b N(b), v the network's root value.
//
//   GumbelRule gumbel(GumbelOptions(), /*n_mcts=*/16);
//   gumbel.StartEpisode(seed);
//   PONDER_ASSIGN_OR_RETURN(StepPlan plan, gumbel.PlanStep(context, &search));
//   // plan.action and plan.policy are set
//
// Options: --gumbel_considered_actions (>= 1), --gumbel_c_visit (>= 0),
// --gumbel_c_scale (> 0) and --gumbel_spread_floor (>= 0, default 0: Mctx). The
// noise comes only from the seed of StartEpisode; no state is carried across
// episodes (State() is empty).
#ifndef PONDER_PLANNING_GUMBEL_RULE_H_
#define PONDER_PLANNING_GUMBEL_RULE_H_

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "absl/status/statusor.h"
#include "planning/planning_options.h"
#include "planning/planning_rule.h"
#include "planning/rule_registration.h"

namespace ponder {

class GumbelRule final : public PlanningRule {
 public:
  static const RuleRegistration& Registration();

  // `options` in their registered ranges, n_mcts >= 1.
  GumbelRule(const GumbelOptions& options, int n_mcts)
      : options_(options), n_mcts_(n_mcts) {}

  void StartEpisode(uint64_t seed) override { rng_.seed(seed); }
  absl::StatusOr<StepPlan> PlanStep(const StepContext& context,
                                    RootSearch* search) override;

 private:
  // g + l + sigma(q_hat) for every action, from the root as it is now.
  void Score(const RootSearch& search);

  GumbelOptions options_;
  int n_mcts_;
  std::mt19937_64 rng_;
  // Per step, by action: logits, noise, sigma(q_hat), the score and this
  // step's traces; and the actions still in the halving, best first.
  std::vector<double> logits_;
  std::vector<double> noise_;
  std::vector<double> sigma_;
  std::vector<double> score_;
  std::vector<int> step_visits_;
  std::vector<int> remaining_;
};

}  // namespace ponder

#endif  // PONDER_PLANNING_GUMBEL_RULE_H_
