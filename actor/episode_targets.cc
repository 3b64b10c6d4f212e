#include "actor/episode_targets.h"

#include <cmath>
#include <limits>

namespace ponder {

EpisodeDiagnostics DiagnoseEpisode(const std::vector<StepRecord>& steps) {
  EpisodeDiagnostics diagnostics;
  if (steps.empty()) return diagnostics;
  double return_to_go = 0.0;
  for (auto step = steps.rbegin(); step != steps.rend(); ++step) {
    return_to_go += step->reward;
    const double error = step->sample.value - return_to_go;
    diagnostics.value_bias += error;
    diagnostics.value_abs_error += std::abs(error);
    for (float p : step->sample.policy) {
      if (p > 0.0f) diagnostics.policy_entropy -= p * std::log(p);
    }
  }
  const double n = static_cast<double>(steps.size());
  diagnostics.value_bias /= n;
  diagnostics.value_abs_error /= n;
  diagnostics.policy_entropy /= n;
  return diagnostics;
}

void UseReturnsAsValueTargets(std::vector<StepRecord>* steps) {
  double return_to_go = 0.0;
  for (auto step = steps->rbegin(); step != steps->rend(); ++step) {
    return_to_go += step->reward;
    step->sample.value = static_cast<float>(return_to_go);
  }
}

namespace {

// The float nearest `bound` on the inside of it (toward `inward`).
float FloatWithin(double bound, double inward) {
  const float nearest = static_cast<float>(bound);
  if (nearest > bound && inward < bound) {
    return std::nextafter(nearest, -std::numeric_limits<float>::infinity());
  }
  if (nearest < bound && inward > bound) {
    return std::nextafter(nearest, std::numeric_limits<float>::infinity());
  }
  return nearest;
}

}  // namespace

int ClampValueTargets(const Interval& bounds, std::vector<StepRecord>* steps) {
  const float low = FloatWithin(bounds.low, bounds.high);
  const float high = FloatWithin(bounds.high, bounds.low);
  int clamped = 0;
  for (StepRecord& step : *steps) {
    float& value = step.sample.value;
    if (value < low) {
      value = low;
      ++clamped;
    } else if (value > high) {
      value = high;
      ++clamped;
    }
  }
  return clamped;
}

}  // namespace ponder
