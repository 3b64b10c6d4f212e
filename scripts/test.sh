#!/usr/bin/env bash
# Sets up, builds and runs the tests; CI (.ci/run) runs all five stages.
#   native    build/ (scripts/build.sh) and the whole suite but the
#             container and Slurm tests
#   containers  a Docker engine (../shared/tools/container-engine, as root),
#             then the container tests in build/ (label containers): the
#             image built once, the compose cluster run, stopped and killed
#   slurm     Slurm and munge (scripts/setup.sh --slurm), a one-host cluster
#             of their daemons (tests/e2e/slurm/cluster.sh, as root), then
#             the Slurm tests in build/ (label slurm): sweeps and a
#             distributed run submitted through the scripts `ponder
#             --emit=slurm` writes; the daemons stopped by their PIDs
#   sanitize  build-asan/: clang with AddressSanitizer and UBSan (errors
#             fatal), the whole suite again
#   fuzz      build-fuzz/: the libFuzzer targets (fuzz/), a fixed number of
#             runs each from a fixed seed; any crash fails
#
#   test.sh [native|containers|slurm|sanitize|fuzz]...   # default: native
#
# Tests read ../shared/reference/.
set -euo pipefail
cd "$(dirname "$0")/.."
stages=("$@")
((${#stages[@]})) || stages=(native)
jobs=$(nproc)

# configure_clang DIR OPTION...: an optimised clang tree with OPTIONs on.
# Line tables are all the debug information a sanitizer's report needs
# (file and line of every frame); full -g doubles the link time.
configure_clang() {
  local dir=$1
  shift
  ./scripts/setup.sh --sanitize
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
    -DCMAKE_CXX_COMPILER=clang++-14 "${@/#/-D}" >/dev/null
}

# A sanitizer report says where; UBSan's then gives the whole stack.
export UBSAN_OPTIONS=print_stacktrace=1

for stage in "${stages[@]}"; do
  echo "== test.sh: $stage, started $(date -u +%T)"
  SECONDS=0
  case $stage in
    native)
      ./scripts/build.sh
      ctest --test-dir build --output-on-failure -j"$jobs" \
        -LE "containers|slurm"
      ;;
    containers)
      # Without an engine (not root, no tool, dockerd fails) the container
      # tests skip, saying why.
      if [[ $(id -u) -eq 0 && -x ../shared/tools/container-engine ]]; then
        ../shared/tools/container-engine ||
          echo "test.sh: no container engine; the container tests will skip"
      fi
      ./scripts/build.sh
      ctest --test-dir build --output-on-failure -L containers
      ;;
    slurm)
      # Only `ponder` is needed (nothing to do after the native stage).
      ./scripts/setup.sh --slurm
      cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPONDER_NATIVE=ON \
        >/dev/null
      cmake --build build --target ponder -j"$jobs"
      # Without root (the daemons need it) the Slurm tests skip, saying why.
      cluster=""
      if [[ $(id -u) -eq 0 ]]; then
        cluster=$(mktemp -d /tmp/ponder-slurm-cluster.XXXXXX)
        trap 'tests/e2e/slurm/cluster.sh stop "$cluster"' EXIT
        eval "$(tests/e2e/slurm/cluster.sh start "$cluster")"
      fi
      ctest --test-dir build --output-on-failure -j"$jobs" -L slurm
      if [[ -n $cluster ]]; then
        tests/e2e/slurm/cluster.sh stop "$cluster"
        trap - EXIT
        rm -rf "$cluster"
        unset SLURM_CONF
      fi
      ;;
    sanitize)
      configure_clang build-asan PONDER_SANITIZE=ON PONDER_BUILD_BENCHMARKS=OFF
      cmake --build build-asan -j"$jobs"
      # The container tests run the image's own (uninstrumented) build; the
      # Slurm tests need the slurm stage's cluster. Two tests of results,
      # not of memory, run natively only: same files under a CPU load the
      # test makes (the modeled runs it repeats run in other tests too) and
      # MountainCar's learning (a long run of code the others exercise).
      ctest --test-dir build-asan --output-on-failure -j"$jobs" \
        -LE "containers|slurm" \
        -E "SameSettingsGiveTheSameFilesUnderAnyLoad|MountainCarLearningTest"
      ;;
    fuzz)
      configure_clang build-fuzz PONDER_FUZZ=ON
      cmake --build build-fuzz --target ponder_fuzzers -j"$jobs"
      # Verbose: each target's line of executions, rate and crashes.
      ctest --test-dir build-fuzz -L fuzz --verbose -j"$jobs"
      ;;
    *)
      echo "usage: test.sh [native|containers|slurm|sanitize|fuzz]..." >&2
      exit 2
      ;;
  esac
  echo "== test.sh: $stage passed in $SECONDS s"
done
