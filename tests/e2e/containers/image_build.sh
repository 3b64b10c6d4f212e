#!/usr/bin/env bash
# The container tests' setup: the image, built once from docker/Dockerfile
# as a user builds it, for the other container tests.
#
#   image_build.sh SOURCE_DIR IMAGE
#
# Skips (77), saying why, without root or a Docker engine (scripts/test.sh
# containers starts one with ../shared/tools/container-engine). A failed
# image build fails.
set -euo pipefail
source_dir=${1:?usage: image_build.sh SOURCE_DIR IMAGE}
image=${2:?usage: image_build.sh SOURCE_DIR IMAGE}

container_test=container_image_build
source "$(dirname "$0")/require_engine.sh"

# The engine has no bridge: the build's package installs use the host's
# network.
start=$SECONDS
docker build --network=host -f "$source_dir/docker/Dockerfile" -t "$image" \
  "$source_dir" || { echo "FAIL: docker build of $image failed"; exit 1; }
echo "built $image in $((SECONDS - start)) s;" \
  "$(docker image inspect -f '{{.Size}}' "$image") bytes"
