#include "common/deadline.h"

#include <algorithm>
#include <limits>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace ponder {

absl::StatusOr<BudgetKind> ParseBudgetKind(std::string_view text) {
  if (text == "wall") return BudgetKind::kWall;
  if (text == "cpu") return BudgetKind::kCpu;
  return absl::InvalidArgumentError(absl::StrCat(
      "--budget_kind must be wall or cpu, not '", std::string(text), "'"));
}

const char* BudgetKindName(BudgetKind kind) {
  return kind == BudgetKind::kWall ? "wall" : "cpu";
}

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

void GlobalBudget::Start() {
  started_ = true;
  start_wall_ = clock_->WallSeconds();
  start_cpu_ = clock_->CpuSeconds();
  peer_cpu_.clear();
}

void GlobalBudget::ReportPeerCpu(int peer, double cpu_seconds) {
  if (!started_ || kind_ != BudgetKind::kCpu) return;
  double& known = peer_cpu_[peer];
  known = std::max(known, cpu_seconds);
}

double GlobalBudget::Used() const {
  if (!started_) return 0.0;
  if (kind_ == BudgetKind::kWall) return clock_->WallSeconds() - start_wall_;
  double used = clock_->CpuSeconds() - start_cpu_;
  for (const auto& [peer, cpu] : peer_cpu_) used += cpu;
  return used;
}

double GlobalBudget::Overshoot() const {
  return std::max(0.0, Used() - budget_seconds_);
}

}  // namespace ponder
