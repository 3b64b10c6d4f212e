#include "planning/kl_rule.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/status_macros.h"

namespace ponder {
namespace {

void RootVisits(const RootSearch& search, std::vector<double>* out) {
  out->clear();
  for (const ActionStats& stats : search.RootStats()) {
    out->push_back(stats.visits);
  }
}

}  // namespace

const RuleRegistration& KlRule::Registration() {
  static const auto* const registration = new RuleRegistration{
      .name = "kl",
      .summary =
          "stop when the root's visits settle, paced to a mean of --n_mcts",
      .options =
          {{"kl_threshold",
            "--planning=kl: the starting stop threshold on KL(old || new) of "
            "the root visits per trace; the rule paces it.",
            Field(&PlanningOptions::kl_threshold, FinitePositive())},
           {"kl_pace",
            "--planning=kl: how fast the log threshold follows a step's "
            "relative excess over --n_mcts.",
            Field(&PlanningOptions::kl_pace, FinitePositive())},
           {"kl_bank",
            "--planning=kl: saved traces a step may spend, as a multiple of "
            "--n_mcts; no step runs more than (1 + kl_bank) * n_mcts.",
            Field(&PlanningOptions::kl_bank, FiniteAtLeast(0))}},
      .max_traces = &KlRule::MaxTraces,
      .make = [](const PlanningOptions& options, int n_mcts) {
        return std::make_unique<KlRule>(n_mcts, options);
      }};
  return *registration;
}

int KlRule::MaxTraces(const PlanningOptions& options, int n_mcts) {
  return static_cast<int>(
      std::min(1e9, std::floor((1.0 + options.kl_bank) * n_mcts)));
}

double VisitKl(absl::Span<const double> old_visits,
               absl::Span<const double> new_visits) {
  double old_total = 0.0, new_total = 0.0;
  for (double n : old_visits) old_total += n;
  for (double n : new_visits) new_total += n;
  if (old_total <= 0.0 || new_total <= 0.0) return 0.0;
  double kl = 0.0;
  for (size_t a = 0; a < old_visits.size() && a < new_visits.size(); ++a) {
    if (old_visits[a] <= 0.0) continue;
    const double p = old_visits[a] / old_total;
    const double q = new_visits[a] / new_total;
    kl += p * std::log(p / q);
  }
  return std::max(0.0, kl);
}

KlRule::KlRule(int n_mcts, const PlanningOptions& options)
    : n_mcts_(n_mcts),
      pace_(options.kl_pace),
      bank_cap_(options.kl_bank * n_mcts),
      max_traces_(MaxTraces(options, n_mcts)),
      log_threshold_(
          std::clamp(std::log(options.kl_threshold), kMinLogThreshold, 0.0)) {}

absl::StatusOr<StepPlan> KlRule::PlanStep(const StepContext& context,
                                          RootSearch* search) {
  const int actions = search->num_actions();
  const int allowance =
      std::min(max_traces_, static_cast<int>(std::floor(n_mcts_ + bank_)));
  PONDER_RETURN_IF_ERROR(search->Run(1).status());
  if (search->stopped()) return StepPlan();
  RootVisits(*search, &old_visits_);
  const double threshold = std::exp(log_threshold_);
  while (search->traces() < allowance) {
    const int chunk = std::min(actions, allowance - search->traces());
    PONDER_RETURN_IF_ERROR(search->Run(chunk).status());
    if (search->stopped()) return StepPlan();
    RootVisits(*search, &new_visits_);
    if (VisitKl(old_visits_, new_visits_) / chunk < threshold) break;
    old_visits_.swap(new_visits_);
  }
  const double traces = search->traces();
  log_threshold_ =
      std::clamp(log_threshold_ + pace_ * (traces - n_mcts_) / n_mcts_,
                 kMinLogThreshold, 0.0);
  bank_ = std::clamp(bank_ + n_mcts_ - traces, 0.0, bank_cap_);
  return StepPlan();
}

std::vector<double> KlRule::State() const { return {log_threshold_, bank_}; }

absl::Status KlRule::Restore(absl::Span<const double> state) {
  if (state.size() != 2 || !(state[0] >= kMinLogThreshold) ||
      !(state[0] <= 0.0) || !(state[1] >= 0.0) || !(state[1] <= bank_cap_)) {
    return absl::InvalidArgumentError(
        "planning: the kl rule's state must be {log threshold in [-40, 0], "
        "bank in [0, kl_bank * n_mcts]}");
  }
  log_threshold_ = state[0];
  bank_ = state[1];
  return absl::OkStatus();
}

}  // namespace ponder
