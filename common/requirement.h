// What a setting's value must be: a predicate and its text for errors, such
// as "--kl_pace must be finite and > 0 (got '0')".
//
//   Requirement<int> positive = AtLeast(1);
//   if (!positive.met(value)) ... positive.text  // ">= 1"
//
// Shared by the experiment settings' table (settings/experiment_settings.h)
// and the planning rules' options (planning/rule_registration.h), so a range
// reads the same wherever it is checked.
#ifndef PONDER_COMMON_REQUIREMENT_H_
#define PONDER_COMMON_REQUIREMENT_H_

#include <cmath>
#include <functional>
#include <string>

#include "absl/strings/str_cat.h"

namespace ponder {

template <typename T>
struct Requirement {
  std::string text;
  std::function<bool(const T&)> met;
};

template <typename T>
Requirement<T> AtLeast(T min) {
  return {absl::StrCat(">= ", min),
          [min](const T& value) { return value >= min; }};
}

template <typename T>
Requirement<T> InRange(T min, T max) {
  return {absl::StrCat("in [", min, ", ", max, "]"),
          [min, max](const T& value) { return value >= min && value <= max; }};
}

inline Requirement<double> FiniteAtLeast(double min) {
  return {absl::StrCat("finite and >= ", min), [min](const double& value) {
            return std::isfinite(value) && value >= min;
          }};
}

// A probability or weight: in [0, 1], or (0, 1] if zero is excluded.
inline Requirement<double> UnitInterval(bool zero_allowed) {
  return {zero_allowed ? "in [0, 1]" : "in (0, 1]",
          [zero_allowed](const double& value) {
            return (zero_allowed ? value >= 0.0 : value > 0.0) && value <= 1.0;
          }};
}

inline Requirement<double> FinitePositive() {
  return {"finite and > 0", [](const double& value) {
            return std::isfinite(value) && value > 0.0;
          }};
}

}  // namespace ponder

#endif  // PONDER_COMMON_REQUIREMENT_H_
