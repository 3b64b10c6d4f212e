# Shared by the container tests (sourced, not run): the compose cluster of
# docker/docker-compose.yml on a real Docker engine, every service on the
# host's network (compose.host.yml), in a compose project of its own.
#
#   source harness.sh NAME SOURCE_DIR IMAGE   # skips (77) without an engine
#   write_flags --budget=20s ...   the flagfile learner and actors read:
#                                  deploy/experiment.flags, then these
#   compose up -d                  docker-compose on this test's project
#   start_run ACTORS FLAG...       up in the background, into the budget
#   run_file summary.json          a path in the run directory (runs volume)
#   json FILE EXPR                 EXPR of the JSON in FILE (python, as `d`)
#   fail MESSAGE                   print FAIL and exit 1
#
# On exit, failed or not, the project's containers and volumes are removed;
# on failure the services' logs are printed first.

container_test=${1:?usage: source harness.sh NAME SOURCE_DIR IMAGE}
source_dir=${2:?usage: source harness.sh NAME SOURCE_DIR IMAGE}
export PONDER_IMAGE=${3:?usage: source harness.sh NAME SOURCE_DIR IMAGE}

fail() {
  echo "FAIL: $*"
  exit 1
}

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/require_engine.sh"
docker image inspect "$PONDER_IMAGE" >/dev/null 2>&1 ||
  fail "no image $PONDER_IMAGE: container_image_build builds it"

# Readable by the image's user: the flagfile is mounted from here.
work=$(mktemp -d "/tmp/ponder-$container_test.XXXXXX")
chmod 755 "$work"
# One project per test process: its own containers, volumes and run.
project="ponder-$container_test-$$"
export RUN_NAME=$container_test
export PONDER_TEST_FLAGS=$work/experiment.flags
# A port free now on loopback (the learner binds it on the host network).
LEARNER_PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export LEARNER_PORT

compose() {
  docker-compose -p "$project" -f "$source_dir/docker/docker-compose.yml" \
    -f "$here/compose.host.yml" "$@"
}

cleanup() {
  local status=$?
  if ((status != 0)); then
    compose logs --no-color --tail=30 2>&1 || true
  fi
  compose down -v --remove-orphans -t 5 >/dev/null 2>&1 || true
  if [[ -n $(docker ps -aq --filter "label=com.docker.compose.project=$project") ]]; then
    echo "FAIL: containers of $project are left"
    status=1
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

write_flags() {
  { cat "$source_dir/deploy/experiment.flags"; printf '%s\n' "$@"; } \
    >"$PONDER_TEST_FLAGS"
  chmod 644 "$PONDER_TEST_FLAGS"
}

# The run directory in the project's `runs` volume, as the host sees it.
run_file() {
  local volume
  volume=$(docker volume inspect -f '{{.Mountpoint}}' "${project}_runs") ||
    fail "no runs volume ${project}_runs"
  echo "$volume/$RUN_NAME/$1"
}

json() {
  python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' \
    "$1" "$2"
}

# await_state STATE: waits up to 120 s for the learner to report STATE.
await_state() {
  local progress
  progress=$(run_file progress.json)
  for _ in $(seq 240); do
    [[ -f $progress ]] && [[ $(json "$progress" 'd["state"]' 2>/dev/null) == "$1" ]] &&
      return 0
    sleep 0.5
  done
  fail "the learner never reported state $1"
}

# start_run ACTORS FLAG...: the cluster up in the background with ACTORS
# actors and these flags, a few seconds into its budget.
start_run() {
  export ACTORS=$1
  write_flags "${@:2}"
  compose up --no-build -d learner actor
  await_state running
  sleep 3  # into the budget, so that there is something to report
}

# The container ids of a service, one a line.
containers_of() {
  compose ps -q "$1"
}
