// What a run's global budget counts: wall seconds, CPU seconds or modeled
// seconds (budget/budget_meter.h says what each charges). This header holds
// only the kind and its names, flag text and wire value, so that settings
// (settings/experiment_config.h) can hold a kind without the meters:
//
//   absl::StatusOr<BudgetKind> kind = ParseBudgetKind("modeled");
//   start->set_budget_kind(ToProto(*kind));
#ifndef PONDER_BUDGET_BUDGET_KIND_H_
#define PONDER_BUDGET_BUDGET_KIND_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ponder {
namespace proto {
enum BudgetKind : int;  // proto/ponder.proto
}  // namespace proto

enum class BudgetKind { kWall, kCpu, kModeled };

// "wall", "cpu" or "modeled"; anything else is InvalidArgument naming
// --budget_kind.
absl::StatusOr<BudgetKind> ParseBudgetKind(std::string_view text);
const char* BudgetKindName(BudgetKind kind);
// Flag syntax (absl/flags/marshalling.h): wall, cpu or modeled.
bool AbslParseFlag(absl::string_view text, BudgetKind* kind,
                   std::string* error);
std::string AbslUnparseFlag(BudgetKind kind);

// The wire's value; a value that names no kind reads as wall (validation
// refuses such a Start before it is read).
proto::BudgetKind ToProto(BudgetKind kind);
BudgetKind FromProto(proto::BudgetKind kind);

// Whether a budget of `kind` charges at a cost profile's prices, so that
// --cost_profile must name one.
bool IsPriced(BudgetKind kind);

}  // namespace ponder

#endif  // PONDER_BUDGET_BUDGET_KIND_H_
