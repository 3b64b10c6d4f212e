// A Python environment's class: where it comes from, importing it, and what
// an instance of it declares (Gymnasium's Env API, by duck typing). Used by
// python_environment.cc; the GIL must be held for everything but parsing.
//
//   PONDER_ASSIGN_OR_RETURN(PythonClassName name, ParsePythonClassName(
//       "python:tests/pybridge/cartpole_env.py:CartPole"));
//   GilLock gil;
//   PONDER_ASSIGN_OR_RETURN(pybind11::object type, ImportClass(name));
//   PONDER_ASSIGN_OR_RETURN(EnvSpec spec,
//       DescribeInstance(type(), name.label, /*time_limit=*/std::nullopt));
#ifndef PONDER_PYBRIDGE_PYTHON_CLASS_H_
#define PONDER_PYBRIDGE_PYTHON_CLASS_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "envs/environment.h"
#include "pybridge/interpreter.h"

namespace ponder {

// "python:FILE.py:CLASS" or "python:MODULE:CLASS", taken apart at the last
// colon (a file's path may hold colons; a class never does). CLASS may be
// dotted (Outer.Inner).
struct PythonClassName {
  std::string label;   // the whole name, for errors
  std::string source;  // FILE.py or MODULE
  std::string class_name;
  bool is_file = false;  // source ends in ".py"
};

absl::StatusOr<PythonClassName> ParsePythonClassName(absl::string_view name);

// The class. A file is imported once per process, as a module of its own
// (so that copy and pickle find its classes), with its folder first on
// sys.path so that it can import its neighbours; a module is imported by
// name from sys.path (PYTHONPATH). Errors name the file or module.
absl::StatusOr<pybind11::object> ImportClass(const PythonClassName& name);

// The sizes, bounds and time limit an instance declares: action_space.n,
// observation_space.shape (one dimension), .low and .high, reward_range
// (unbounded if absent) and the time limit: `time_limit` if given (the
// --time_limit option), else spec.max_episode_steps, max_episode_steps or
// time_limit of the instance. Errors are InvalidArgument naming `label` and
// the attribute.
absl::StatusOr<EnvSpec> DescribeInstance(pybind11::handle env,
                                         absl::string_view label,
                                         std::optional<int> time_limit);

// `value` as a double (a float, an int, a numpy scalar); `what` names it in
// the error.
absl::StatusOr<double> ToDouble(pybind11::handle value, absl::string_view what);

}  // namespace ponder

#endif  // PONDER_PYBRIDGE_PYTHON_CLASS_H_
