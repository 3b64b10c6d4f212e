#include "budget/budget_kind.h"

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "proto/ponder.pb.h"

namespace ponder {
namespace {

struct KindEntry {
  BudgetKind kind;
  const char* name;
  proto::BudgetKind wire;
  bool priced;
};

// Every kind once; its name is its flag text.
constexpr KindEntry kKinds[] = {
    {BudgetKind::kWall, "wall", proto::BUDGET_KIND_WALL, false},
    {BudgetKind::kCpu, "cpu", proto::BUDGET_KIND_CPU, false},
    {BudgetKind::kModeled, "modeled", proto::BUDGET_KIND_MODELED, true},
};

const KindEntry& EntryFor(BudgetKind kind) {
  for (const KindEntry& entry : kKinds) {
    if (entry.kind == kind) return entry;
  }
  return kKinds[0];
}

}  // namespace

absl::StatusOr<BudgetKind> ParseBudgetKind(std::string_view text) {
  for (const KindEntry& entry : kKinds) {
    if (text == entry.name) return entry.kind;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("--budget_kind must be wall, cpu or modeled, not '",
                   std::string(text), "'"));
}

const char* BudgetKindName(BudgetKind kind) { return EntryFor(kind).name; }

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

proto::BudgetKind ToProto(BudgetKind kind) { return EntryFor(kind).wire; }

BudgetKind FromProto(proto::BudgetKind kind) {
  for (const KindEntry& entry : kKinds) {
    if (entry.wire == kind) return entry.kind;
  }
  return BudgetKind::kWall;
}

bool IsPriced(BudgetKind kind) { return EntryFor(kind).priced; }

}  // namespace ponder
