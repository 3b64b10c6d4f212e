#include "pybridge/python_environment.h"

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/checksum.h"
#include "common/file_util.h"
#include "common/status_macros.h"
#include "envs/options.h"
#include "envs/registry.h"
#include "pybridge/interpreter.h"
#include "pybridge/python_class.h"

namespace ponder {
namespace py = pybind11;
namespace {

// One snapshot's Python state: what get_state() returned or a deep copy of
// the environment, released under the GIL. Or, from an environment that had
// failed, its error.
class PythonSnapshot final : public SnapshotPayload {
 public:
  PythonSnapshot(py::object state, std::vector<double> observation, int steps,
                 bool done, size_t state_bytes)
      : state_(std::move(state)),
        observation_(std::move(observation)),
        steps_(steps),
        done_(done),
        state_bytes_(state_bytes) {}
  explicit PythonSnapshot(absl::Status failure)
      : failure_(std::move(failure)) {}
  ~PythonSnapshot() override {
    if (!state_) return;
    GilLock gil;
    state_ = py::object();
  }

  size_t MemoryBytes() const override {
    return sizeof(*this) + observation_.capacity() * sizeof(double) +
           state_bytes_;
  }

  const absl::Status& failure() const { return failure_; }
  const py::object& state() const { return state_; }
  const std::vector<double>& observation() const { return observation_; }
  int steps() const { return steps_; }
  bool done() const { return done_; }

 private:
  absl::Status failure_;
  py::object state_;
  std::vector<double> observation_;
  int steps_ = 0;
  bool done_ = false;
  size_t state_bytes_ = 0;
};

// The environment's Python objects, released under the GIL.
struct PythonObjects {
  py::object env;
  // Bound methods of env, looked up once (and again when a deep copy
  // replaces env).
  py::object reset;
  py::object step;
  // Both or neither: without them snapshots deep-copy env.
  py::object get_state;
  py::object set_state;
  py::object deepcopy;

  void Bind() {
    reset = env.attr("reset");
    step = env.attr("step");
  }
  bool has_state_methods() const { return static_cast<bool>(get_state); }
};

std::string Repr(py::handle value) {
  try {
    return py::repr(value);
  } catch (const py::error_already_set&) {
    return "an unprintable value";
  }
}

class PythonEnvironment final : public Environment {
 public:
  PythonEnvironment(std::string label, const EnvSpec& spec, uint64_t owner,
                    std::unique_ptr<PythonObjects> objects)
      : label_(std::move(label)),
        spec_(spec),
        owner_(owner),
        objects_(std::move(objects)),
        observation_(spec.observation_size, 0.0) {}

  ~PythonEnvironment() override {
    GilLock gil;
    objects_.reset();
  }

  std::string_view name() const override { return label_; }
  int observation_size() const override { return spec_.observation_size; }
  int num_actions() const override { return spec_.num_actions; }
  int time_limit() const override { return spec_.max_episode_steps; }
  int elapsed_steps() const override { return steps_; }

  void Reset(uint64_t seed) override {
    if (!failure_.ok()) return;
    GilLock gil;
    const std::string what = absl::StrCat("reset(seed=", seed, ")");
    try {
      Started(objects_->reset(py::arg("seed") = seed), what).IgnoreError();
    } catch (const py::error_already_set& error) {
      Fail(Raised(what, error)).IgnoreError();
    }
  }

  absl::Status ResetTo(absl::Span<const double> initial_state) override {
    PONDER_RETURN_IF_ERROR(failure_);
    for (size_t i = 0; i < initial_state.size(); ++i) {
      if (!std::isfinite(initial_state[i])) {
        return absl::InvalidArgumentError(absl::StrCat(
            label_, ": initial state value ", i, " is not finite"));
      }
    }
    GilLock gil;
    const std::string what =
        absl::StrCat("reset_to([", absl::StrJoin(initial_state, ", "), "])");
    try {
      if (!py::hasattr(objects_->env, "reset_to")) {
        return absl::FailedPreconditionError(absl::StrCat(
            label_,
            ": the class defines no reset_to(state) to start from a "
            "given state"));
      }
      py::list state;
      for (double value : initial_state) state.append(value);
      return Started(objects_->env.attr("reset_to")(state), what);
    } catch (const py::error_already_set& error) {
      return Fail(Raised(what, error));
    }
  }

  absl::StatusOr<StepResult> Step(int action) override {
    PONDER_RETURN_IF_ERROR(failure_);
    if (done_) {
      return absl::FailedPreconditionError(
          absl::StrCat(label_, ": step after the episode ended (reset first)"));
    }
    if (action < 0 || action >= spec_.num_actions) {
      return absl::InvalidArgumentError(absl::StrCat(label_, ": action ",
                                                     action, " outside [0, ",
                                                     spec_.num_actions, ")"));
    }
    GilLock gil;
    py::object argument =
        py::reinterpret_steal<py::object>(PyLong_FromLong(action));
    py::object returned = py::reinterpret_steal<py::object>(
        PyObject_CallOneArg(objects_->step.ptr(), argument.ptr()));
    const auto what = [action] { return absl::StrCat("step(", action, ")"); };
    if (!returned) return Fail(Raised(what(), py::error_already_set()));
    PyObject* tuple = returned.ptr();
    if (!PyTuple_Check(tuple) || PyTuple_GET_SIZE(tuple) != 5) {
      return Fail(Malformed(what(), returned,
                            "(obs, reward, terminated, truncated, info)"));
    }
    PONDER_RETURN_IF_ERROR(ReadObservation(PyTuple_GET_ITEM(tuple, 0), what));
    StepResult result;
    result.reward = PyFloat_AsDouble(PyTuple_GET_ITEM(tuple, 1));
    const int terminated = PyObject_IsTrue(PyTuple_GET_ITEM(tuple, 2));
    const int truncated = PyObject_IsTrue(PyTuple_GET_ITEM(tuple, 3));
    if (PyErr_Occurred() != nullptr || std::isnan(result.reward)) {
      PyErr_Clear();
      return Fail(Malformed(what(), returned,
                            "(obs, reward, terminated, truncated, info) with "
                            "a number as reward"));
    }
    ++steps_;
    result.terminated = terminated == 1;
    result.truncated = truncated == 1 || steps_ >= spec_.max_episode_steps;
    done_ = result.terminated || result.truncated;
    return result;
  }

  void Observe(absl::Span<double> out) const override {
    std::copy(observation_.begin(), observation_.end(), out.begin());
  }

  Snapshot Save() const override {
    if (!failure_.ok()) return Failed(failure_);
    GilLock gil;
    const char* what =
        objects_->has_state_methods() ? "get_state()" : "copy.deepcopy(env)";
    py::object state;
    try {
      state = objects_->has_state_methods() ? objects_->get_state()
                                            : objects_->deepcopy(objects_->env);
    } catch (const py::error_already_set& error) {
      return Failed(Fail(Raised(what, error)));
    }
    if (!state_bytes_.has_value()) state_bytes_ = StateBytes(state);
    return Snapshot(owner_, std::make_shared<const PythonSnapshot>(
                                std::move(state), observation_, steps_, done_,
                                *state_bytes_));
  }

  absl::Status Restore(const Snapshot& snapshot) override {
    if (snapshot.owner() != owner_) {
      return absl::InvalidArgumentError(
          absl::StrCat(label_,
                       ": snapshot comes from another environment or other "
                       "options"));
    }
    const auto* saved = dynamic_cast<const PythonSnapshot*>(snapshot.payload());
    if (saved == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat(label_, ": malformed snapshot"));
    }
    if (!saved->failure().ok()) return Fail(saved->failure());
    PONDER_RETURN_IF_ERROR(failure_);
    GilLock gil;
    try {
      if (objects_->has_state_methods()) {
        objects_->set_state(saved->state());
      } else {
        // The snapshot stays as it was: later restores start from it too.
        objects_->env = objects_->deepcopy(saved->state());
        objects_->Bind();
      }
    } catch (const py::error_already_set& error) {
      return Fail(Raised(objects_->has_state_methods()
                             ? "set_state(state)"
                             : "copy.deepcopy(snapshot)",
                         error));
    }
    observation_ = saved->observation();
    steps_ = saved->steps();
    done_ = saved->done();
    return absl::OkStatus();
  }

 private:
  // Keeps the first failure; returns it.
  absl::Status Fail(absl::Status status) const {
    if (failure_.ok()) failure_ = std::move(status);
    return failure_;
  }

  // A Python exception as the environment's error.
  absl::Status Raised(absl::string_view what,
                      const py::error_already_set& error) const {
    const absl::Status status = RaisedStatus(what, error);
    return absl::Status(status.code(),
                        absl::StrCat(label_, ": ", status.message()));
  }

  Snapshot Failed(absl::Status failure) const {
    return Snapshot(owner_,
                    std::make_shared<const PythonSnapshot>(std::move(failure)));
  }

  absl::Status Malformed(absl::string_view what, py::handle returned,
                         absl::string_view expected) const {
    return absl::InvalidArgumentError(absl::StrCat(
        label_, ": ", what, " returned ", Repr(returned), ", not ", expected));
  }

  // reset's or reset_to's (obs, info).
  absl::Status Started(py::handle returned, absl::string_view what) {
    if (!PyTuple_Check(returned.ptr()) ||
        PyTuple_GET_SIZE(returned.ptr()) != 2) {
      return Fail(Malformed(what, returned, "(obs, info)"));
    }
    PONDER_RETURN_IF_ERROR(ReadObservation(PyTuple_GET_ITEM(returned.ptr(), 0),
                                           [&] { return std::string(what); }));
    steps_ = 0;
    done_ = false;
    return absl::OkStatus();
  }

  template <typename What>
  absl::Status ReadObservation(PyObject* observation, const What& what) {
    py::object values = py::reinterpret_steal<py::object>(
        PySequence_Fast(observation, "not a sequence"));
    if (!values ||
        PySequence_Fast_GET_SIZE(values.ptr()) != spec_.observation_size) {
      PyErr_Clear();
      return Fail(absl::InvalidArgumentError(absl::StrCat(
          label_, ": ", what(), " returned the observation ", Repr(observation),
          "; observation_space.shape is (", spec_.observation_size, ",)")));
    }
    PyObject** items = PySequence_Fast_ITEMS(values.ptr());
    for (int i = 0; i < spec_.observation_size; ++i) {
      const double value = PyFloat_CheckExact(items[i])
                               ? PyFloat_AS_DOUBLE(items[i])
                               : PyFloat_AsDouble(items[i]);
      if ((value == -1.0 && PyErr_Occurred() != nullptr) || std::isnan(value)) {
        PyErr_Clear();
        return Fail(absl::InvalidArgumentError(absl::StrCat(
            label_, ": ", what(), " returned the observation ",
            Repr(observation), ", whose value ", i, " is not a number")));
      }
      observation_[i] = value;
    }
    return absl::OkStatus();
  }

  // About the bytes a state holds, for the search tree's memory accounting:
  // the length of its pickle, or its shallow size if it has none.
  static size_t StateBytes(py::handle state) {
    try {
      return py::len(py::module_::import("pickle").attr("dumps")(state));
    } catch (const py::error_already_set&) {
    }
    try {
      return py::module_::import("sys").attr("getsizeof")(state).cast<size_t>();
    } catch (const py::error_already_set&) {
      return 0;
    }
  }

  const std::string label_;
  const EnvSpec spec_;
  const uint64_t owner_;
  std::unique_ptr<PythonObjects> objects_;
  std::vector<double> observation_;
  int steps_ = 0;
  bool done_ = false;
  // Save() is const but may fail, and the first Save measures the size.
  mutable absl::Status failure_;
  mutable std::optional<size_t> state_bytes_;
};

struct Loaded {
  std::unique_ptr<PythonObjects> objects;
  EnvSpec spec;
};

// The class instantiated and what it declares. `config.name` names it.
absl::StatusOr<Loaded> Load(const EnvConfig& config) {
  PONDER_RETURN_IF_ERROR(CheckOptionNames(config, {"time_limit"}));
  PONDER_ASSIGN_OR_RETURN(PythonClassName name,
                          ParsePythonClassName(config.name));
  std::optional<int> time_limit;
  if (config.options.contains("time_limit")) {
    PONDER_ASSIGN_OR_RETURN(time_limit,
                            IntOption(config, "time_limit", 0, /*min=*/1,
                                      /*max=*/kMaxTimeLimit));
  }
  PONDER_RETURN_IF_ERROR(StartInterpreter());
  GilLock gil;
  PONDER_ASSIGN_OR_RETURN(py::object type, ImportClass(name));
  Loaded loaded;
  loaded.objects = std::make_unique<PythonObjects>();
  PythonObjects& objects = *loaded.objects;
  try {
    objects.env = type();
  } catch (const py::error_already_set& error) {
    absl::Status status =
        RaisedStatus(absl::StrCat(name.class_name, "()"), error);
    return absl::Status(status.code(),
                        absl::StrCat(name.label, ": ", status.message()));
  }
  PONDER_ASSIGN_OR_RETURN(
      loaded.spec, DescribeInstance(objects.env, name.label, time_limit));
  const auto defines = [&objects](const char* method) {
    return PyCallable_Check(
               py::getattr(objects.env, method, py::none()).ptr()) == 1;
  };
  try {
    for (const char* method : {"reset", "step"}) {
      if (!defines(method)) {
        return absl::InvalidArgumentError(absl::StrCat(
            name.label, ": the environment has no ", method, "() method"));
      }
    }
    objects.Bind();
    const bool gets = defines("get_state");
    const bool sets = defines("set_state");
    if (gets != sets) {
      return absl::InvalidArgumentError(absl::StrCat(
          name.label, ": the environment defines ",
          gets ? "get_state() but no set_state(state)"
               : "set_state(state) but no get_state()",
          "; define both, or neither for snapshots by copy.deepcopy"));
    }
    if (gets) {
      objects.get_state = objects.env.attr("get_state");
      objects.set_state = objects.env.attr("set_state");
    }
    objects.deepcopy = py::module_::import("copy").attr("deepcopy");
  } catch (const py::error_already_set& error) {
    return absl::InvalidArgumentError(
        absl::StrCat(name.label, ": ",
                     RaisedStatus("reading its methods", error).message()));
  }
  return loaded;
}

// Releases the objects under the GIL when the environment is not built.
void Release(Loaded& loaded) {
  if (loaded.objects == nullptr) return;
  GilLock gil;
  loaded.objects.reset();
}

}  // namespace

absl::StatusOr<std::unique_ptr<Environment>> MakePythonEnvironment(
    const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(Loaded loaded, Load(config));
  const EnvConfig resolved = {
      config.name,
      {{"time_limit", absl::StrCat(loaded.spec.max_episode_steps)}}};
  return std::make_unique<PythonEnvironment>(config.name, loaded.spec,
                                             SnapshotOwner(resolved),
                                             std::move(loaded.objects));
}

absl::StatusOr<EnvSpec> DescribePythonEnvironment(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(Loaded loaded, Load(config));
  Release(loaded);
  return loaded.spec;
}

absl::StatusOr<std::string> PythonFileHash(const EnvConfig& config) {
  PONDER_ASSIGN_OR_RETURN(PythonClassName name,
                          ParsePythonClassName(config.name));
  if (!name.is_file) return std::string();
  absl::StatusOr<std::string> bytes = ReadFile(name.source);
  if (!bytes.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(name.label, ": cannot read ",
                                                   name.source, ": ",
                                                   bytes.status().message()));
  }
  return absl::StrFormat("%016x", Checksum64(*bytes));
}

void RegisterPythonEnvironments() {
  RegisterEnvironmentLoader(&kPythonRegistration);
}

}  // namespace ponder
