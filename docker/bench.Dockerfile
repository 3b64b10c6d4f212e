# The search and network benchmarks (bench/search_bench, bench/net_bench)
# built as an image's `ponder` is: on top of that image's build stage, so
# with its compiler and its -march, for comparing the image variants with a
# native build (README.md, "Image variants", has the ratios).
#
#   docker build --network=host -f docker/Dockerfile --target build \
#     --build-arg PONDER_CPU=x86-64-v3 -t ponder:build-x86-64-v3 .
#   docker build --network=host -f docker/bench.Dockerfile \
#     --build-arg BUILD=ponder:build-x86-64-v3 -t ponder-bench:x86-64-v3 docker
#   docker run --rm --network=host ponder-bench:x86-64-v3 \
#     ./search_bench --benchmark_filter=BM_Search/ --benchmark_repetitions=5
#
# (No PONDER_CPU for the portable image.) The first build reuses the image
# build's layers; the second adds Google Benchmark and GoogleTest (which
# -DPONDER_BUILD_TESTS=ON looks for) and compiles the benchmarks alone.
ARG BUILD=ponder:build
FROM ${BUILD}
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libbenchmark-dev libgtest-dev libgmock-dev \
 && rm -rf /var/lib/apt/lists/*
# Reconfiguring keeps the cached PONDER_MARCH, so the libraries are reused.
RUN cmake -S . -B /build -DPONDER_BUILD_TESTS=ON >/dev/null \
 && cmake --build /build --target search_bench net_bench -j"$(nproc)"
WORKDIR /build/bench
