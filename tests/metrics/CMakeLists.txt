# Prometheus metrics: the text, a run's and a sweep's families, the
# endpoint (metrics_test); a live learner's output through promtool and
# scraped by a real Prometheus server (prometheus_test.py, label prometheus).
ponder_test(metrics_test metrics_test.cc
  LIBS ponder_metrics ponder_rundir ponder_sweepdir)
add_test(NAME prometheus_test
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/prometheus_test.py
    --ponder=$<TARGET_FILE:ponder>)
set_tests_properties(prometheus_test PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "metrics;prometheus")
