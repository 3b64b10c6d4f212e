# The HTTP servers' common part (cpp-httplib, Debian's libcpp-httplib-dev):
# `ponder serve`'s page and the metrics of --metrics_bind.
add_library(ponder_http http_server.cc)
target_link_libraries(ponder_http PUBLIC ponder_base absl::status
  absl::statusor absl::strings PRIVATE PkgConfig::HTTPLIB)
