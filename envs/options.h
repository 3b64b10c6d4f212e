// Option parsing shared by every environment factory in the registry.
//
// Each factory checks the option names it accepts, reads each option with its
// default, and tags snapshots with the owner of its *resolved* options (so an
// explicit default and an omitted option give the same owner):
//
//   PONDER_RETURN_IF_ERROR(CheckOptionNames(config, {"time_limit"}));
//   PONDER_ASSIGN_OR_RETURN(
//       int limit, IntOption(config, "time_limit", /*default_value=*/200,
//                            /*min=*/1, /*max=*/kMaxTimeLimit));
//   uint64_t owner = SnapshotOwner(
//       {"cartpole", {{"time_limit", absl::StrCat(limit)}}});
//
// Every error is InvalidArgument and names the environment and the option.
#ifndef PONDER_ENVS_OPTIONS_H_
#define PONDER_ENVS_OPTIONS_H_

#include <cstdint>
#include <initializer_list>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/env_config.h"

namespace ponder {

// The largest time_limit any environment accepts.
inline constexpr int kMaxTimeLimit = 1000000;

// Fails on the first option of `config` not in `allowed`, listing `allowed`.
absl::Status CheckOptionNames(const EnvConfig& config,
                              std::initializer_list<absl::string_view> allowed);

// Option `key` as an integer in [min, max]; `default_value` if not set.
absl::StatusOr<int> IntOption(const EnvConfig& config, absl::string_view key,
                              int default_value, int min, int max);

// Option `key`, which must be one of `choices`; `default_value` if not set.
absl::StatusOr<std::string> ChoiceOption(
    const EnvConfig& config, absl::string_view key,
    absl::string_view default_value,
    std::initializer_list<absl::string_view> choices);

// A stable 64-bit tag (Checksum64 of resolved.Canonical()) for
// Snapshot::owner.
// `resolved` must list every option with its effective value.
uint64_t SnapshotOwner(const EnvConfig& resolved);

}  // namespace ponder

#endif  // PONDER_ENVS_OPTIONS_H_
