#include "common/operation_counts.h"

namespace ponder {

Json OperationCountsJson(const OperationCounts& counts) {
  return {
      {"traces", counts.traces},
      {"path_steps", counts.path_steps},
      {"model_steps", counts.model_steps},
      {"evaluations", counts.evaluations},
      {"real_steps", counts.real_steps},
      {"episodes", counts.episodes},
      {"updates", counts.updates},
      {"update_samples", counts.update_samples},
      {"training_calls", counts.training_calls},
  };
}

}  // namespace ponder
