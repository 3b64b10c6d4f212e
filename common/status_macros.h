// Early-return helpers for absl::Status and absl::StatusOr.
//
//   PONDER_RETURN_IF_ERROR(env->Restore(snapshot));
//   PONDER_ASSIGN_OR_RETURN(StepResult step, env->Step(action));
#ifndef PONDER_COMMON_STATUS_MACROS_H_
#define PONDER_COMMON_STATUS_MACROS_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define PONDER_RETURN_IF_ERROR(expr)                 \
  do {                                               \
    const absl::Status ponder_status_ = (expr);      \
    if (!ponder_status_.ok()) return ponder_status_; \
  } while (0)

#define PONDER_STATUS_CONCAT_INNER_(a, b) a##b
#define PONDER_STATUS_CONCAT_(a, b) PONDER_STATUS_CONCAT_INNER_(a, b)

#define PONDER_ASSIGN_OR_RETURN(lhs, expr) \
  PONDER_ASSIGN_OR_RETURN_IMPL_(           \
      PONDER_STATUS_CONCAT_(ponder_statusor_, __LINE__), lhs, expr)

#define PONDER_ASSIGN_OR_RETURN_IMPL_(statusor, lhs, expr) \
  auto statusor = (expr);                                  \
  if (!statusor.ok()) return std::move(statusor).status(); \
  lhs = std::move(statusor).value()

#endif  // PONDER_COMMON_STATUS_MACROS_H_
