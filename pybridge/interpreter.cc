#include "pybridge/interpreter.h"

#include <mutex>
#include <string>

#include "absl/strings/str_cat.h"

namespace ponder {
namespace py = pybind11;
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

absl::Status Start() {
  PyPreConfig preconfig;
  PyPreConfig_InitPythonConfig(&preconfig);
  // LeakSanitizer scans the heap and the globals for pointers, not the
  // memory Python's own allocator maps for small objects; the objects only
  // those hold would all be reported as leaked at exit. Under ASan every
  // object therefore comes from malloc, where LeakSanitizer sees them all.
  if (kAddressSanitizer) preconfig.allocator = PYMEM_ALLOCATOR_MALLOC;
  PyStatus status = Py_PreInitialize(&preconfig);
  if (PyStatus_Exception(status)) {
    return absl::InternalError(absl::StrCat(
        "cannot start Python: ", status.err_msg ? status.err_msg : "?"));
  }
  PyConfig config;
  PyConfig_InitPythonConfig(&config);
  config.install_signal_handlers = 0;
  status = Py_InitializeFromConfig(&config);
  PyConfig_Clear(&config);
  if (PyStatus_Exception(status)) {
    return absl::InternalError(absl::StrCat(
        "cannot start Python: ", status.err_msg ? status.err_msg : "?"));
  }
  // The main thread lets go of the GIL; each call takes it (GilLock).
  PyEval_SaveThread();
  return absl::OkStatus();
}

}  // namespace

absl::Status StartInterpreter() {
  static std::once_flag once;
  static absl::Status* started = nullptr;
  std::call_once(once, [] {
    // A host that embeds Python itself already started it.
    started = new absl::Status(Py_IsInitialized() ? absl::OkStatus() : Start());
  });
  return *started;
}

absl::Status RaisedStatus(absl::string_view what,
                          const py::error_already_set& error) {
  std::string type = "an exception";
  std::string message;
  std::string place;
  try {
    type = py::str(error.type().attr("__name__"));
    message = py::str(error.value());
    py::object trace = error.trace();
    const auto frame = [](const py::object& object) {
      return object && !object.is_none();
    };
    // The innermost frame: where the exception was raised.
    while (frame(trace) && frame(trace.attr("tb_next"))) {
      trace = trace.attr("tb_next");
    }
    if (frame(trace)) {
      place = absl::StrCat(
          " (",
          py::str(trace.attr("tb_frame").attr("f_code").attr("co_filename"))
              .cast<std::string>(),
          ":", trace.attr("tb_lineno").cast<int>(), ")");
    }
  } catch (const py::error_already_set&) {
    // An exception whose text cannot be read is still named by its type.
  } catch (const py::cast_error&) {
  }
  return absl::UnknownError(absl::StrCat(
      what, " raised ", type, message.empty() ? "" : ": ", message, place));
}

}  // namespace ponder
