# Sourced first by every container test: exits 77 (ctest's skip), saying
# why, unless this process can use a Docker engine. Expects container_test,
# the test's name.
if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: $container_test needs root for the Docker engine; run it as" \
    "root (CI does)"
  exit 77
fi
if ! docker info >/dev/null 2>&1; then
  echo "SKIP: $container_test: no Docker engine answers; start one with" \
    "../shared/tools/container-engine (scripts/test.sh containers does)"
  exit 77
fi
