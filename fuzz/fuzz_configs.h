// The experiments whose wire shapes and files the fuzz targets and their
// seed corpus use: one per registered environment, with a small network so that
// a Weights message or a checkpoint is a few kilobytes and each fuzz run is
// quick (the checks do not depend on the network's size).
//
//   for (const ExperimentConfig& config : FuzzConfigs()) ...
#ifndef PONDER_FUZZ_FUZZ_CONFIGS_H_
#define PONDER_FUZZ_FUZZ_CONFIGS_H_

#include <string>
#include <vector>

#include "envs/registry.h"
#include "settings/experiment_config.h"

namespace ponder {

inline std::vector<ExperimentConfig> FuzzConfigs() {
  std::vector<ExperimentConfig> configs;
  for (const std::string& env : EnvironmentNames()) {
    ExperimentConfig config;
    config.env.name = env;
    config.hidden_units = 8;
    config.hidden_layers = 1;
    configs.push_back(config);
  }
  return configs;
}

}  // namespace ponder

#endif  // PONDER_FUZZ_FUZZ_CONFIGS_H_
