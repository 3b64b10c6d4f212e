# Test-only override of docker/docker-compose.yml: every service on the
# host's network (the test engine has no bridges, and test traffic stays on
# loopback), the actors reaching the learner at 127.0.0.1 under its service
# name, and the test's own flagfile (its short budget) instead of
# deploy/experiment.flags. harness.sh sets the variables.
version: "2.4"

services:
  keys:
    network_mode: host
  learner:
    network_mode: host
    volumes:
      - ${PONDER_TEST_FLAGS}:/config/experiment.flags:ro
  actor:
    network_mode: host
    extra_hosts:
      - "learner:127.0.0.1"
    volumes:
      - ${PONDER_TEST_FLAGS}:/config/experiment.flags:ro
