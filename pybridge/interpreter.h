// The embedded CPython interpreter the Python environments run in, and the
// translation of Python exceptions into absl::Status.
//
// The interpreter starts once per process, on the first use, and is never
// finalized: snapshots holding Python objects may outlive every environment,
// and a finalized interpreter cannot free them. It installs no signal
// handlers (Ponder's Ctrl-C handling stays in charge). Between calls no
// thread holds the GIL; every call into Python holds a GilLock:
//
//   PONDER_RETURN_IF_ERROR(StartInterpreter());
//   GilLock gil;
//   try {
//     env.attr("step")(action);
//   } catch (pybind11::error_already_set& error) {
//     return RaisedStatus("step(1)", error);  // "step(1) raised ValueError:
//     ..."
//   }
#ifndef PONDER_PYBRIDGE_INTERPRETER_H_
#define PONDER_PYBRIDGE_INTERPRETER_H_

#include <Python.h>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "pybind11/pybind11.h"

namespace ponder {

// Starts the interpreter if it has not started; thread-safe. Fails (every
// time) if it could not start.
absl::Status StartInterpreter();

// Holds the GIL for its lifetime, from any thread, once the interpreter has
// started.
class GilLock {
 public:
  GilLock() : state_(PyGILState_Ensure()) {}
  ~GilLock() { PyGILState_Release(state_); }
  GilLock(const GilLock&) = delete;
  GilLock& operator=(const GilLock&) = delete;

 private:
  PyGILState_STATE state_;
};

// "`what` raised TYPE: MESSAGE (FILE:LINE)", the place being where the
// exception was raised, as an Unknown error. The GIL must be held.
absl::Status RaisedStatus(absl::string_view what,
                          const pybind11::error_already_set& error);

}  // namespace ponder

#endif  // PONDER_PYBRIDGE_INTERPRETER_H_
