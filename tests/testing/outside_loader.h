// A loader of environments from outside Ponder for tests that need one
// without Python (envs/registry.h): every name "outside:..." makes a
// CartPole.
//
//   RegisterEnvironmentLoader(&kOutsideLoader);
//   MakeEnvironment({"outside:anything", {}});
#ifndef PONDER_TESTS_TESTING_OUTSIDE_LOADER_H_
#define PONDER_TESTS_TESTING_OUTSIDE_LOADER_H_

#include "envs/cartpole.h"
#include "envs/env_registration.h"

namespace ponder {

inline constexpr EnvRegistration kOutsideLoader = {
    .name = "outside",
    .state_layout = "",
    .paper_exploration = {},
    .make = &MakeCartPole,
    .describe = &DescribeCartPole};

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_OUTSIDE_LOADER_H_
