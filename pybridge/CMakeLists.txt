# Environments written in Python (python:FILE.py:CLASS), in an embedded
# CPython through pybind11. Its own library, so that only what links it (the
# `ponder` binary, its tests and benchmarks) links libpython: Debian's, as
# pkg-config's python3-embed names it, not whichever python3 is first on
# PATH.
set(PYBIND11_NOPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)
pkg_check_modules(PYTHON3_EMBED REQUIRED IMPORTED_TARGET python3-embed)

add_library(ponder_pybridge
  interpreter.cc
  python_class.cc
  python_environment.cc
)
target_link_libraries(ponder_pybridge
  PUBLIC ponder_base ponder_envs absl::status absl::statusor
  PRIVATE ponder_common pybind11::headers PkgConfig::PYTHON3_EMBED
  absl::strings absl::str_format)
