#include "pybridge/python_class.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "common/checksum.h"
#include "common/status_macros.h"
#include "envs/options.h"

namespace ponder {
namespace py = pybind11;
namespace {

constexpr absl::string_view kPrefix = "python:";

absl::Status Invalid(absl::string_view label, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat(label, ": ", what));
}

// The attribute `name` of `object`, or nullopt if it has none (or it is
// None, which Gymnasium uses for "not given").
absl::StatusOr<std::optional<py::object>> OptionalAttribute(
    py::handle object, const char* name, absl::string_view label) {
  try {
    if (!py::hasattr(object, name)) return std::nullopt;
    py::object value = object.attr(name);
    if (value.is_none()) return std::nullopt;
    return value;
  } catch (const py::error_already_set& error) {
    return Invalid(
        label, RaisedStatus(absl::StrCat("reading ", name), error).message());
  }
}

absl::StatusOr<py::object> Attribute(py::handle object, const char* name,
                                     absl::string_view label,
                                     absl::string_view path) {
  PONDER_ASSIGN_OR_RETURN(std::optional<py::object> value,
                          OptionalAttribute(object, name, label));
  if (!value.has_value()) {
    return Invalid(label, absl::StrCat("the environment has no ", path));
  }
  return *std::move(value);
}

absl::StatusOr<int> ToInt(py::handle value, absl::string_view label,
                          absl::string_view what, int min, int max) {
  // bool is an int in Python; an integral float is not an int here.
  if (!PyIndex_Check(value.ptr()) || PyBool_Check(value.ptr())) {
    return Invalid(label, absl::StrCat(what, " must be an integer (got ",
                                       std::string(py::repr(value)), ")"));
  }
  const long long number = PyLong_AsLongLong(value.ptr());
  if (PyErr_Occurred() != nullptr || number < min || number > max) {
    PyErr_Clear();
    return Invalid(
        label, absl::StrCat(what, " must be in [", min, ", ", max, "] (got ",
                            std::string(py::repr(value)), ")"));
  }
  return static_cast<int>(number);
}

// `values` (a sequence of `size` numbers, or one number for all) as
// doubles.
absl::StatusOr<std::vector<double>> Bounds(py::handle values, int size,
                                           absl::string_view label,
                                           absl::string_view what) {
  std::vector<double> out(size);
  if (!PySequence_Check(values.ptr())) {
    absl::StatusOr<double> one = ToDouble(values, what);
    if (!one.ok()) return Invalid(label, one.status().message());
    std::fill(out.begin(), out.end(), *one);
    return out;
  }
  const Py_ssize_t length = PySequence_Size(values.ptr());
  if (length != size) {
    PyErr_Clear();
    return Invalid(label,
                   absl::StrCat(what, " must hold ", size, " values (got ",
                                std::string(py::repr(values)), ")"));
  }
  for (int i = 0; i < size; ++i) {
    py::object item =
        py::reinterpret_steal<py::object>(PySequence_GetItem(values.ptr(), i));
    absl::StatusOr<double> value =
        item ? ToDouble(item, absl::StrCat(what, "[", i, "]"))
             : absl::InvalidArgumentError(absl::StrCat(what, "[", i, "]"));
    if (!value.ok() || std::isnan(*value)) {
      PyErr_Clear();
      return Invalid(label, absl::StrCat(what, "[", i, "] must be a number"));
    }
    out[i] = *value;
  }
  return out;
}

// The time limit the instance declares, if any.
absl::StatusOr<std::optional<int>> DeclaredTimeLimit(py::handle env,
                                                     absl::string_view label) {
  PONDER_ASSIGN_OR_RETURN(std::optional<py::object> spec,
                          OptionalAttribute(env, "spec", label));
  if (spec.has_value()) {
    PONDER_ASSIGN_OR_RETURN(
        std::optional<py::object> steps,
        OptionalAttribute(*spec, "max_episode_steps", label));
    if (steps.has_value()) {
      return ToInt(*steps, label, "spec.max_episode_steps", 1, kMaxTimeLimit);
    }
  }
  for (const char* name : {"max_episode_steps", "time_limit"}) {
    PONDER_ASSIGN_OR_RETURN(std::optional<py::object> steps,
                            OptionalAttribute(env, name, label));
    if (steps.has_value()) return ToInt(*steps, label, name, 1, kMaxTimeLimit);
  }
  return std::nullopt;
}

absl::StatusOr<py::object> ImportFile(const PythonClassName& name) {
  std::error_code error;
  const std::filesystem::path path =
      std::filesystem::absolute(name.source, error);
  if (error || !std::filesystem::is_regular_file(path, error)) {
    return Invalid(name.label, absl::StrCat("no Python file ", name.source));
  }
  // One module per file, whatever its name, so that two files called
  // env.py do not meet, nor shadow a module of the standard library.
  const std::string module_name = absl::StrFormat(
      "_ponder_env_%s_%016x", path.stem().string(), Checksum64(path.string()));
  py::dict modules = py::module_::import("sys").attr("modules");
  if (modules.contains(module_name)) return modules[module_name.c_str()];
  py::list sys_path = py::module_::import("sys").attr("path");
  const py::str folder(path.parent_path().string());
  if (!sys_path.contains(folder)) sys_path.insert(0, folder);
  py::module_ util = py::module_::import("importlib.util");
  py::object spec =
      util.attr("spec_from_file_location")(module_name, path.string());
  py::object module = util.attr("module_from_spec")(spec);
  modules[module_name.c_str()] = module;
  try {
    spec.attr("loader").attr("exec_module")(module);
  } catch (...) {
    PyDict_DelItemString(modules.ptr(), module_name.c_str());
    PyErr_Clear();
    throw;
  }
  return module;
}

}  // namespace

absl::StatusOr<double> ToDouble(py::handle value, absl::string_view what) {
  const double number = PyFloat_AsDouble(value.ptr());
  if (number == -1.0 && PyErr_Occurred() != nullptr) {
    PyErr_Clear();
    return absl::InvalidArgumentError(absl::StrCat(
        what, " must be a number (got ", std::string(py::repr(value)), ")"));
  }
  return number;
}

absl::StatusOr<PythonClassName> ParsePythonClassName(absl::string_view name) {
  PythonClassName parsed;
  parsed.label = std::string(name);
  const size_t colon = name.rfind(':');
  if (!absl::StartsWith(name, kPrefix) || colon < kPrefix.size()) {
    return Invalid(name,
                   "expected python:FILE.py:CLASS or python:MODULE:CLASS");
  }
  parsed.source =
      std::string(name.substr(kPrefix.size(), colon - kPrefix.size()));
  parsed.class_name = std::string(name.substr(colon + 1));
  if (parsed.source.empty() || parsed.class_name.empty()) {
    return Invalid(name,
                   "expected python:FILE.py:CLASS or python:MODULE:CLASS");
  }
  parsed.is_file = absl::EndsWith(parsed.source, ".py");
  return parsed;
}

absl::StatusOr<py::object> ImportClass(const PythonClassName& name) {
  absl::StatusOr<py::object> module;
  try {
    module = name.is_file ? ImportFile(name)
                          : py::module_::import(name.source.c_str());
  } catch (const py::error_already_set& error) {
    return Invalid(
        name.label,
        RaisedStatus(absl::StrCat("importing ", name.source), error).message());
  }
  PONDER_RETURN_IF_ERROR(module.status());
  py::object found = *std::move(module);
  for (absl::string_view part : absl::StrSplit(name.class_name, '.')) {
    const std::string attribute(part);
    if (!py::hasattr(found, attribute.c_str())) {
      return Invalid(name.label,
                     absl::StrCat(name.source, " has no ", name.class_name));
    }
    found = found.attr(attribute.c_str());
  }
  if (!PyCallable_Check(found.ptr())) {
    return Invalid(name.label, absl::StrCat(name.class_name, " in ",
                                            name.source, " is not a class"));
  }
  return found;
}

absl::StatusOr<EnvSpec> DescribeInstance(py::handle env,
                                         absl::string_view label,
                                         std::optional<int> time_limit) {
  EnvSpec spec;
  PONDER_ASSIGN_OR_RETURN(py::object actions, Attribute(env, "action_space",
                                                        label, "action_space"));
  PONDER_ASSIGN_OR_RETURN(py::object n,
                          Attribute(actions, "n", label, "action_space.n"));
  PONDER_ASSIGN_OR_RETURN(
      spec.num_actions,
      ToInt(n, label, "action_space.n", 1, std::numeric_limits<int>::max()));
  PONDER_ASSIGN_OR_RETURN(
      py::object observations,
      Attribute(env, "observation_space", label, "observation_space"));
  PONDER_ASSIGN_OR_RETURN(
      py::object shape,
      Attribute(observations, "shape", label, "observation_space.shape"));
  if (!PySequence_Check(shape.ptr()) || PySequence_Size(shape.ptr()) != 1) {
    PyErr_Clear();
    return Invalid(label, absl::StrCat("observation_space.shape must have one "
                                       "dimension (got ",
                                       std::string(py::repr(shape)), ")"));
  }
  PONDER_ASSIGN_OR_RETURN(spec.observation_size,
                          ToInt(py::reinterpret_steal<py::object>(
                                    PySequence_GetItem(shape.ptr(), 0)),
                                label, "observation_space.shape[0]", 1,
                                std::numeric_limits<int>::max()));
  PONDER_ASSIGN_OR_RETURN(py::object low, Attribute(observations, "low", label,
                                                    "observation_space.low"));
  PONDER_ASSIGN_OR_RETURN(
      py::object high,
      Attribute(observations, "high", label, "observation_space.high"));
  PONDER_ASSIGN_OR_RETURN(
      std::vector<double> lows,
      Bounds(low, spec.observation_size, label, "observation_space.low"));
  PONDER_ASSIGN_OR_RETURN(
      std::vector<double> highs,
      Bounds(high, spec.observation_size, label, "observation_space.high"));
  for (int i = 0; i < spec.observation_size; ++i) {
    spec.observation_bounds.push_back({lows[i], highs[i]});
  }
  PONDER_ASSIGN_OR_RETURN(std::optional<py::object> reward_range,
                          OptionalAttribute(env, "reward_range", label));
  if (reward_range.has_value()) {
    PONDER_ASSIGN_OR_RETURN(std::vector<double> range,
                            Bounds(*reward_range, 2, label, "reward_range"));
    spec.reward = {range[0], range[1]};
  }
  for (const Interval& bounds : spec.observation_bounds) {
    if (!(bounds.low <= bounds.high)) {
      return Invalid(label, "observation_space.low exceeds .high");
    }
  }
  if (!(spec.reward.low <= spec.reward.high)) {
    return Invalid(label, "reward_range's low exceeds its high");
  }
  if (time_limit.has_value()) {
    spec.max_episode_steps = *time_limit;
  } else {
    PONDER_ASSIGN_OR_RETURN(std::optional<int> declared,
                            DeclaredTimeLimit(env, label));
    if (!declared.has_value()) {
      return Invalid(label,
                     "the environment declares no time limit "
                     "(spec.max_episode_steps, max_episode_steps or "
                     "time_limit); give --time_limit");
    }
    spec.max_episode_steps = *declared;
  }
  return spec;
}

}  // namespace ponder
