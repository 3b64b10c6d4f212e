#!/usr/bin/env bash
# Installs what Ponder needs (scripts/setup.sh) and builds it into build/.
# Local builds target the host CPU; the Docker image builds portably.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPONDER_NATIVE=ON >/dev/null
cmake --build build -j"$(nproc)"
