# A Ponder cluster on one host: one learner and ACTORS actors.
#
#   export ACTORS=4   # the one setting for the number of actors (default 2)
#   docker-compose -f docker/docker-compose.yml build
#   docker-compose -f docker/docker-compose.yml up --exit-code-from learner \
#     learner actor
#
# (Name the services: --exit-code-from stops everything when any attached
# container exits, and the one-shot `keys` service exits first. `up -d`
# needs no names.)
#
# Every connection is CURVE-authenticated (docs/security.md). The `keys`
# service runs `ponder keygen` once into the `keys` volume: the learner's
# pair in /keys and the actors' pair in /keys/clients, the directory of
# client public keys the learner admits. To use keys made elsewhere, fill
# the volume with the same layout (e.g. `docker cp`) before the first `up`;
# `docker-compose down -v` deletes them with the runs.
#
# ACTORS sets both the learner's --actors and the actor service's scale; if
# you pass `--scale actor=N` as well, use the same N. The experiment's
# settings live in deploy/experiment.flags (shared with Kubernetes), results
# in the `runs` volume under /runs/${RUN_NAME:-experiment}. LEARNER_PORT
# (default 5555) is the learner's port. Version 2.4 for
# `scale`, `init` and the resource limits without swarm.
version: "2.4"

x-ponder: &ponder
  image: ${PONDER_IMAGE:-ponder:0.1.0}
  build:
    context: ..
    dockerfile: docker/Dockerfile
  # An init process as PID 1 forwards SIGTERM to ponder and reaps children.
  init: true
  volumes:
    - ../deploy/experiment.flags:/config/experiment.flags:ro

services:
  # One-shot: makes the key pairs the first time (keygen never replaces one).
  keys:
    <<: *ponder
    entrypoint: ["sh", "-ec"]
    command:
      - >-
        [ -f /keys/learner.key ] || ponder keygen --out=/keys --name=learner;
        [ -f /keys/clients/actor.key ] ||
        ponder keygen --out=/keys/clients --name=actor
    volumes:
      - keys:/keys

  learner:
    <<: *ponder
    command:
      - learner
      - --flagfile=/config/experiment.flags
      - --bind=tcp://*:${LEARNER_PORT:-5555}
      - --curve_key=/keys/learner.key
      - --authorized_keys=/keys/clients
      - --actors=${ACTORS:-2}
      - --out=/runs/${RUN_NAME:-experiment}
      # Reached only on the compose network (the prometheus service).
      - --metrics_bind=0.0.0.0:9100
    volumes:
      - ../deploy/experiment.flags:/config/experiment.flags:ro
      - keys:/keys:ro
      - runs:/runs
    depends_on:
      keys:
        condition: service_completed_successfully
    healthcheck:
      # The probe needs a client key the learner admits, like an actor.
      test: ["CMD", "ponder", "probe", "--connect=tcp://127.0.0.1:${LEARNER_PORT:-5555}", "--timeout=2s",
             "--curve_key=/keys/clients/actor.key", "--learner_key=/keys/learner.pub"]
      interval: 5s
      timeout: 5s
      retries: 3
      start_period: 5s
    # On SIGTERM the learner writes its report and checkpoint before exiting.
    stop_grace_period: 60s
    # Learner and actors are single-threaded: one core each.
    cpus: 1
    mem_limit: 2g

  actor:
    <<: *ponder
    command:
      - actor
      - --flagfile=/config/experiment.flags
      - --connect=tcp://learner:${LEARNER_PORT:-5555}
      - --curve_key=/keys/clients/actor.key
      - --learner_key=/keys/learner.pub
    volumes:
      - ../deploy/experiment.flags:/config/experiment.flags:ro
      - keys:/keys:ro
    scale: ${ACTORS:-2}
    # Start order only: an actor that comes up first waits for the learner.
    depends_on:
      keys:
        condition: service_completed_successfully
      learner:
        condition: service_started
    restart: on-failure
    healthcheck:
      test: ["CMD", "ponder", "probe", "--connect=tcp://learner:${LEARNER_PORT:-5555}", "--timeout=2s",
             "--curve_key=/keys/clients/actor.key", "--learner_key=/keys/learner.pub"]
      interval: 10s
      timeout: 5s
      retries: 3
    stop_grace_period: 30s
    cpus: 1
    mem_limit: 1g

  # Optional (profile metrics): a Prometheus server scraping the learner's
  # metrics every 5 s (deploy/prometheus.yml), its page on the host at
  # 127.0.0.1:${PROMETHEUS_PORT:-9090}:
  #   docker-compose -f docker/docker-compose.yml --profile metrics up -d
  prometheus:
    image: prom/prometheus:v2.42.0
    profiles: ["metrics"]
    volumes:
      - ../deploy/prometheus.yml:/etc/prometheus/prometheus.yml:ro
    ports:
      - 127.0.0.1:${PROMETHEUS_PORT:-9090}:9090
    depends_on:
      learner:
        condition: service_started

volumes:
  keys:
  runs:
