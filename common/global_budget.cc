#include "common/global_budget.h"

#include <algorithm>
#include <limits>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace ponder {

absl::StatusOr<BudgetKind> ParseBudgetKind(std::string_view text) {
  if (text == "wall") return BudgetKind::kWall;
  if (text == "cpu") return BudgetKind::kCpu;
  if (text == "modeled") return BudgetKind::kModeled;
  return absl::InvalidArgumentError(
      absl::StrCat("--budget_kind must be wall, cpu or modeled, not '",
                   std::string(text), "'"));
}

const char* BudgetKindName(BudgetKind kind) {
  switch (kind) {
    case BudgetKind::kWall:
      return "wall";
    case BudgetKind::kCpu:
      return "cpu";
    case BudgetKind::kModeled:
      return "modeled";
  }
  return "unknown";
}

bool AbslParseFlag(absl::string_view text, BudgetKind* kind,
                   std::string* error) {
  absl::StatusOr<BudgetKind> parsed =
      ParseBudgetKind(std::string_view(text.data(), text.size()));
  if (!parsed.ok()) {
    *error = std::string(parsed.status().message());
    return false;
  }
  *kind = *parsed;
  return true;
}

std::string AbslUnparseFlag(BudgetKind kind) { return BudgetKindName(kind); }

Deadline Deadline::In(Clock* clock, double seconds) {
  return Deadline(clock, clock->WallSeconds() + seconds);
}

bool Deadline::Passed() const { return Remaining() <= 0.0; }

double Deadline::Remaining() const {
  if (clock_ == nullptr) return std::numeric_limits<double>::infinity();
  return at_ - clock_->WallSeconds();
}

GlobalBudget::GlobalBudget(BudgetKind kind, double budget_seconds, Clock* clock)
    : kind_(kind), budget_seconds_(budget_seconds), clock_(clock) {}

void GlobalBudget::Start(double spent_before) {
  started_ = true;
  spent_before_ = kind_ == BudgetKind::kModeled ? 0.0 : spent_before;
  start_wall_ = clock_->WallSeconds();
  start_cpu_ = clock_->CpuSeconds();
  own_modeled_ = 0.0;
  peer_seconds_.clear();
}

void GlobalBudget::ReportPeer(int peer, double seconds) {
  if (!started_ || kind_ == BudgetKind::kWall) return;
  double& known = peer_seconds_[peer];
  known = std::max(known, seconds);
}

double GlobalBudget::Used() const {
  if (!started_) return 0.0;
  if (kind_ == BudgetKind::kWall) {
    return spent_before_ + clock_->WallSeconds() - start_wall_;
  }
  double used = kind_ == BudgetKind::kCpu
                    ? spent_before_ + clock_->CpuSeconds() - start_cpu_
                    : own_modeled_;
  for (const auto& [peer, seconds] : peer_seconds_) used += seconds;
  return used;
}

double GlobalBudget::Overshoot() const {
  return std::max(0.0, Used() - budget_seconds_);
}

}  // namespace ponder
