# Prometheus' configuration for the compose cluster's optional prometheus
# service (docker/docker-compose.yml, profile metrics): the learner's
# metrics (--metrics_bind=0.0.0.0:9100; docs/metrics.md) every 5 s.
global:
  scrape_interval: 5s
scrape_configs:
  - job_name: ponder-learner
    static_configs:
      - targets: ['learner:9100']
