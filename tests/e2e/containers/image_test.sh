#!/usr/bin/env bash
# The image runs `ponder` as its non-root user (uid and gid 10001, which the
# Kubernetes manifests' runAsUser and fsGroup name) and holds no compiler;
# prints its size.
#
#   image_test.sh SOURCE_DIR IMAGE
#
# Skips (77) without root or a Docker engine.
set -euo pipefail
source "$(dirname "$0")/harness.sh" image "$@"

in_image() {
  docker run --rm --network=host --entrypoint "$1" "$PONDER_IMAGE" "${@:2}"
}

[[ $(in_image id -u) == 10001 && $(in_image id -g) == 10001 ]] ||
  fail "the image runs as $(in_image id), not uid and gid 10001"
in_image ponder flags learner >/dev/null || fail "ponder does not run in the image"
# Neither in PATH nor anywhere in the usual bin folders, versioned or not.
compilers=$(in_image sh -c 'for c in cc c++ gcc g++ clang clang++ cpp; do
    command -v "$c"; done
  ls /bin /usr/bin /usr/local/bin | grep -E "^(.*-)?(gcc|g\+\+|clang|clang\+\+|c\+\+|cc)(-[0-9.]+)?$"' || true)
[[ -z $compilers ]] || fail "the image holds compilers: $compilers"
echo "image_test: passed; $PONDER_IMAGE runs as 10001:10001, no compiler," \
  "$(docker image inspect -f '{{.Size}}' "$PONDER_IMAGE") bytes"
