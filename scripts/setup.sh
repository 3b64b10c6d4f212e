#!/usr/bin/env bash
# Installs the Debian packages Ponder needs to build, test and plot.
# Idempotent: packages already present are left alone, so it is cheap to rerun.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libzmq3-dev cppzmq-dev
  libprotobuf-dev protobuf-compiler
  libeigen3-dev nlohmann-json3-dev
  libxxhash-dev
  libbullet-dev
  libabsl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib
  iproute2
  python3-yaml docker-compose
)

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
