#!/usr/bin/env bash
# Installs the Debian packages Ponder needs to build, test and plot.
# Idempotent: packages already present are left alone, so it is cheap to rerun.
#
#   setup.sh [--build-only] [--sanitize] [--slurm] [--no-page] [--list]
#
# --build-only: only what building the libraries and the `ponder` binary
# needs (cmake -DPONDER_BUILD_TESTS=OFF, as docker/Dockerfile builds).
# --no-page: not the chart library of `ponder serve`'s page (uPlot, from the
# npm registry into third_party/npm/, which CMake builds into the binary);
# for builds configured with -DPONDER_SERVE_PAGE=OFF, as docker/Dockerfile's.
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
page=true
list=false
for arg in "$@"; do
  case $arg in
    --build-only) build_only=true ;;
    --sanitize) sanitize=true ;;
    --slurm) slurm=true ;;
    --no-page) page=false ;;
    --list) list=true ;;
    *) echo "usage: setup.sh [--build-only] [--sanitize] [--slurm] [--no-page] [--list]" >&2; exit 2 ;;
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
  libcpp-httplib-dev
)
# The tests and benchmarks, the plots, the deployment and multi-host tests'
# tools, and the browser and Prometheus that `ponder serve`'s and the
# metrics' tests run (tests/serve/, tests/metrics/).
if ! $build_only; then
  packages+=(
    libgtest-dev libgmock-dev libbenchmark-dev
    python3-matplotlib
    iproute2
    python3-yaml docker-compose
    chromium prometheus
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

# `ponder serve`'s chart library, at the version serve/CMakeLists.txt pins
# (with its checksum); nothing is fetched when the page is used.
uplot_version=1.6.32
uplot_dir=$(cd "$(dirname "$0")/.." && pwd)/third_party/npm
if $page; then
  installed=$(sed -n 's/^ *"version": *"\(.*\)",*$/\1/p' \
    "$uplot_dir/node_modules/uplot/package.json" 2>/dev/null || true)
  if [[ $installed == "$uplot_version" ]]; then
    echo "setup: uplot $uplot_version present"
  else
    if ! command -v npm >/dev/null; then
      echo "setup: installing npm (Debian's), for uplot"
      sudo=""
      [[ $(id -u) -ne 0 ]] && sudo="sudo"
      DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq \
        --no-install-recommends npm
    fi
    command -v npm >/dev/null || {
      echo "setup: npm is needed for uplot (the page of ponder serve); or" \
        "run setup.sh --no-page and configure with -DPONDER_SERVE_PAGE=OFF" >&2
      exit 1
    }
    echo "setup: installing uplot $uplot_version into $uplot_dir"
    mkdir -p "$uplot_dir"
    npm install --no-save --no-package-lock --no-audit --no-fund \
      --prefix "$uplot_dir" "uplot@$uplot_version" >/dev/null
  fi
fi
