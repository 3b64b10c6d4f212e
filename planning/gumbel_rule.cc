#include "planning/gumbel_rule.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>

#include "common/status_macros.h"
#include "planning/random_draws.h"

namespace ponder {
namespace {

// Mctx's floor on the spread of the root's Q values when rescaling them.
constexpr double kMinQSpread = 1e-8;

// Halving keeps ceil(m / 2) of m actions, so k actions take ceil(log2 k)
// phases to reach one; a single action takes one phase of all the traces.
int Phases(int k) {
  int phases = 0;
  for (int m = k; m > 1; m = (m + 1) / 2) ++phases;
  return std::max(1, phases);
}

}  // namespace

const RuleRegistration& GumbelRule::Registration() {
  static const auto* const registration = new RuleRegistration{
      .name = "gumbel",
      .options =
          {{"gumbel_considered_actions",
            "--planning=gumbel: root actions sampled for sequential halving "
            "(at most the task's actions and --n_mcts).",
            Field(&PlanningOptions::gumbel, &GumbelOptions::considered_actions,
                  AtLeast(1))},
           {"gumbel_c_visit",
            "--planning=gumbel: c_visit of sigma(q) = (c_visit + max N) "
            "c_scale q.",
            Field(&PlanningOptions::gumbel, &GumbelOptions::c_visit,
                  FiniteAtLeast(0))},
           {"gumbel_c_scale", "--planning=gumbel: c_scale of sigma(q).",
            Field(&PlanningOptions::gumbel, &GumbelOptions::c_scale,
                  FinitePositive())},
           {"gumbel_spread_floor",
            "--planning=gumbel: rescale Q by at least this many of the "
            "search's return scale (its running standard deviation of root "
            "returns) instead of by the root's own spread alone; 0: Mctx's "
            "rescaling.",
            Field(&PlanningOptions::gumbel, &GumbelOptions::spread_floor,
                  FiniteAtLeast(0))}},
      .make = [](const PlanningOptions& options, int n_mcts) {
        return std::make_unique<GumbelRule>(options.gumbel, n_mcts);
      }};
  return *registration;
}

void GumbelRule::Score(const RootSearch& search) {
  const std::vector<ActionStats> stats = search.RootStats();
  const int actions = static_cast<int>(stats.size());
  double visits = 0.0, max_visits = 0.0;
  double visited_prior = 0.0, visited_prior_q = 0.0;
  for (const ActionStats& action : stats) {
    visits += action.visits;
    max_visits = std::max<double>(max_visits, action.visits);
    if (action.visits == 0) continue;
    visited_prior += action.prior;
    visited_prior_q += action.prior * action.q;
  }
  const double root_value = search.root_value();
  const double v_mix =
      visited_prior > 0.0
          ? (root_value + visits * visited_prior_q / visited_prior) /
                (1.0 + visits)
          : root_value;
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (int a = 0; a < actions; ++a) {
    sigma_[a] = stats[a].visits > 0 ? stats[a].q : v_mix;  // completed Q
    low = std::min(low, sigma_[a]);
    high = std::max(high, sigma_[a]);
  }
  const double spread = std::max(
      {high - low, options_.spread_floor * search.return_scale(), kMinQSpread});
  const double scale = (options_.c_visit + max_visits) * options_.c_scale;
  for (int a = 0; a < actions; ++a) {
    sigma_[a] = scale * (sigma_[a] - low) / spread;
    score_[a] = noise_[a] + logits_[a] + sigma_[a];
  }
}

absl::StatusOr<StepPlan> GumbelRule::PlanStep(const StepContext& context,
                                              RootSearch* search) {
  const int actions = search->num_actions();
  const std::vector<ActionStats> stats = search->RootStats();
  logits_.resize(actions);
  noise_.resize(actions);
  sigma_.resize(actions);
  score_.resize(actions);
  step_visits_.assign(actions, 0);
  for (int a = 0; a < actions; ++a) {
    // A prior that underflowed to 0 still gets a finite logit.
    logits_[a] =
        std::log(std::max(stats[a].prior, std::numeric_limits<float>::min()));
    noise_[a] = -std::log(-std::log(OpenUnitUniform(rng_)));
    score_[a] = noise_[a] + logits_[a];
  }
  // Best first; equal scores (measure zero) by index, so the order is a
  // function of the draws alone.
  auto by_score = [this](int a, int b) {
    return score_[a] > score_[b] || (score_[a] == score_[b] && a < b);
  };
  remaining_.resize(actions);
  std::iota(remaining_.begin(), remaining_.end(), 0);
  std::sort(remaining_.begin(), remaining_.end(), by_score);
  remaining_.resize(std::min({options_.considered_actions, actions, n_mcts_}));

  const int phases = Phases(static_cast<int>(remaining_.size()));
  for (int phase = 0; phase < phases; ++phase) {
    const int traces =
        static_cast<int>(static_cast<int64_t>(phase + 1) * n_mcts_ / phases -
                         static_cast<int64_t>(phase) * n_mcts_ / phases);
    const int m = static_cast<int>(remaining_.size());
    for (int j = 0; j < m; ++j) {
      const int count = traces / m + (j < traces % m ? 1 : 0);
      if (count == 0) continue;
      PONDER_ASSIGN_OR_RETURN(int ran,
                              search->RunThrough(remaining_[j], count));
      step_visits_[remaining_[j]] += ran;
      if (search->stopped()) return StepPlan();
    }
    Score(*search);
    std::sort(remaining_.begin(), remaining_.end(), by_score);
    if (phase + 1 < phases) remaining_.resize((m + 1) / 2);
  }

  StepPlan plan;
  int most = 0;
  for (int a : remaining_) most = std::max(most, step_visits_[a]);
  for (int a : remaining_) {
    if (step_visits_[a] == most) {
      plan.action = a;
      break;
    }
  }
  double high = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < actions; ++a)
    high = std::max(high, logits_[a] + sigma_[a]);
  double total = 0.0;
  std::vector<double> weights(actions);
  for (int a = 0; a < actions; ++a) {
    weights[a] = std::exp(logits_[a] + sigma_[a] - high);
    total += weights[a];
  }
  plan.policy.resize(actions);
  for (int a = 0; a < actions; ++a) {
    plan.policy[a] = static_cast<float>(weights[a] / total);
  }
  return plan;
}

}  // namespace ponder
