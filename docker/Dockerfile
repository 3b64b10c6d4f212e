# The Ponder image: `ponder` as the entrypoint, so a container runs one
# subcommand, e.g. `docker run ponder:0.1.0 learner --flagfile=...`.
#
# Build from the repository's top folder:
#   docker build -f docker/Dockerfile -t ponder:0.1.0 .
# (docker-compose.yml and deploy/README.md do this for you.) Where the engine
# has no network bridge (../shared/tools/container-engine), add
# --network=host.
#
# Variant: --build-arg PONDER_CPU=x86-64-v3 (any GCC -march level) builds
# for that CPU level (AVX2, FMA), faster but only for hosts that have it;
# tag it so, e.g. ponder:0.1.0-x86-64-v3. README.md, "Image variants",
# has the benchmark ratios.

# Build stage: the same setup step as the README, for building only (no
# GoogleTest, Google Benchmark or test tools) and without `ponder serve`'s
# page (its chart library comes from npm, which the image has not; the
# image's `ponder serve` serves the JSON endpoints and says so on its page),
# then a portable Release build.
# No -DPONDER_NATIVE: the image must run on any x86-64 host (or any of the
# PONDER_CPU level), not only the one that built it. Only the binary is built (-DPONDER_BUILD_TESTS=OFF): the
# tests read ../shared, which is outside the build context.
FROM debian:bookworm AS build
WORKDIR /src
# Setup first, alone, so the package layer is reused when only sources change.
COPY scripts/setup.sh scripts/setup.sh
RUN ./scripts/setup.sh --build-only --no-page
COPY . .
ARG PONDER_CPU=
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DPONDER_NATIVE=OFF \
      -DPONDER_MARCH="$PONDER_CPU" -DPONDER_BUILD_TESTS=OFF \
      -DPONDER_SERVE_PAGE=OFF \
 && cmake --build /build --target ponder -j"$(nproc)"

# Runtime stage: the shared libraries the binary links and nothing else
# (tests/deploy/dockerfile_test.py checks this list against the binary).
FROM debian:bookworm-slim
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libzmq5 libprotobuf32 libabsl20220623 libbullet3.24 libxxhash0 \
      libcpp-httplib0.11 \
      libpython3.11 \
 && rm -rf /var/lib/apt/lists/*
# A fixed uid so Kubernetes' runAsUser/fsGroup can name it; /runs and /keys
# belong to it so that a fresh named volume mounted there is writable (the
# compose file's run directories and CURVE keys).
RUN groupadd --system --gid 10001 ponder \
 && useradd --system --uid 10001 --gid 10001 --create-home ponder \
 && mkdir /runs /keys && chown ponder:ponder /runs /keys
COPY --from=build /build/cli/ponder /usr/local/bin/ponder
USER 10001:10001
WORKDIR /runs
ENTRYPOINT ["ponder"]
CMD ["--help"]
