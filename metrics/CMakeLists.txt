# Prometheus metrics (--metrics_bind): the text format, one run's metrics
# from its records, a sweep's from its directory, and their HTTP endpoint.
add_library(ponder_metrics
  metric_families.cc
  metrics_server.cc
  run_metrics.cc
  sweep_metrics.cc
)
target_link_libraries(ponder_metrics PUBLIC ponder_base ponder_common
  ponder_http ponder_rundir ponder_sweepdir absl::status absl::statusor
  absl::strings)
