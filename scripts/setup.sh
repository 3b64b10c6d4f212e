#!/usr/bin/env bash
# Installs the Debian packages Ponder needs to build, test and plot.
# Idempotent: packages already present are left alone, so it is cheap to rerun.
#
#   setup.sh [--build-only] [--sanitize] [--slurm] [--list]
#
# --build-only: only what building the libraries and the `ponder` binary
# needs (cmake -DPONDER_BUILD_TESTS=OFF, as docker/Dockerfile builds).
# --sanitize: also clang and its sanitizer and libFuzzer runtimes, for the
# build-asan/ and build-fuzz/ trees (scripts/test.sh sanitize, fuzz).
# --slurm: also Slurm's daemons and clients and munge, for the one-host
# cluster of the Slurm tests (scripts/test.sh slurm,
# tests/e2e/slurm/cluster.sh). Installing them starts no service here: the
# tests start the daemons themselves.
# --list: print the packages, one a line, and install nothing.
set -euo pipefail

build_only=false
sanitize=false
slurm=false
list=false
for arg in "$@"; do
  case $arg in
    --build-only) build_only=true ;;
    --sanitize) sanitize=true ;;
    --slurm) slurm=true ;;
    --list) list=true ;;
    *) echo "usage: setup.sh [--build-only] [--sanitize] [--slurm] [--list]" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config git
  libzmq3-dev cppzmq-dev
  libprotobuf-dev protobuf-compiler
  libeigen3-dev nlohmann-json3-dev
  libxxhash-dev
  libbullet-dev
  libabsl-dev
  pybind11-dev python3-dev
)
# The tests and benchmarks, the plots, and the deployment and multi-host
# tests' tools.
if ! $build_only; then
  packages+=(
    libgtest-dev libgmock-dev libbenchmark-dev
    python3-matplotlib
    iproute2
    python3-yaml docker-compose
  )
fi

if $sanitize; then
  packages+=(clang-14 libclang-rt-14-dev libfuzzer-14-dev)
fi

if $slurm; then
  packages+=(slurm-wlm munge)
fi

if $list; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$p")
done

if ((${#missing[@]})); then
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
