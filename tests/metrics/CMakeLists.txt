# Prometheus metrics: the text, a run's and a sweep's families, the
# endpoint (metrics_test); a live learner's output through promtool and
# scraped by a real Prometheus server (prometheus_test.py, label prometheus).
ponder_test(metrics_test metrics_test.cc
  LIBS ponder_metrics ponder_rundir ponder_sweepdir)
