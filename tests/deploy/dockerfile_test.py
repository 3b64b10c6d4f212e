"""Checks docker/Dockerfile offline, since no Docker engine runs here.

The build stage sets up with scripts/setup.sh, without the test-only
packages (GoogleTest, Google Benchmark), and builds only `ponder`, portably
and without the tests (-DPONDER_BUILD_TESTS=OFF); the runtime stage installs Debian packages that exist and that hold every
shared library the binary links, copies the binary from where CMake puts
it, runs as a non-root user with `ponder` as the entrypoint; compose builds
from the repository top with this Dockerfile; .dockerignore keeps build
trees, run outputs and .git out of the context.

    dockerfile_test.py --source=REPO --ponder=BUILD/cli/ponder --build=BUILD
"""

import json
import os
import re
import subprocess

from deploy_files import DeployFiles, Failures, ToolMissing, arguments, run

DOCKERFILE = "docker/Dockerfile"
# In debian:bookworm-slim already (libc6 is essential; apt needs the others).
BASE_PACKAGES = {"libc6", "libgcc-s1", "libstdc++6"}
# Only the tests and benchmarks need these; the image builds without them.
TEST_PACKAGES = {"libgtest-dev", "libgmock-dev", "libbenchmark-dev"}


def stages(path):
    """[(FROM line, [instructions])], continuation lines joined."""
    with open(path) as f:
        text = re.sub(r"\\\n", " ", f.read())
    result = []
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        if line.upper().startswith("FROM "):
            result.append((line, []))
        elif result:
            result[-1][1].append(line)
    return result


def instructions(stage, keyword):
    return [line[len(keyword):].strip() for line in stage[1]
            if line.upper().startswith(keyword + " ")]


def packages_of(paths):
    """{path: the Debian package owning it} for the paths dpkg knows."""
    # One dpkg call: each one scans every package's file list.
    result = subprocess.run(["dpkg", "-S"] + sorted(paths),
                            capture_output=True, text=True)
    owners = {}
    for line in result.stdout.splitlines():
        package, _, path = line.partition(": ")
        owners[path] = package.split(":")[0]
    return owners


def linked_packages(ponder):
    """{library: package} for the libraries the binary links directly."""
    dynamic = run(["readelf", "-d", ponder])
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]",
                            dynamic))
    paths = {}
    for line in run(["ldd", ponder]).splitlines():
        match = re.match(r"\s*(\S+) => (\S+)", line)
        if match and match.group(1) in needed:
            paths[match.group(1)] = match.group(2)
    # Debian registers a file under /lib or /usr/lib (usrmerge): ask both.
    owners = packages_of(set(paths.values()) |
                         {os.path.realpath(p) for p in paths.values()})
    return {library: owners.get(path, owners.get(os.path.realpath(path)))
            for library, path in paths.items()}


def archive_packages(packages):
    """The subset of packages the Debian archive offers."""
    out = run(["apt-cache", "policy"] + sorted(packages))
    found = re.findall(r"^(\S+):\n\s+Installed: .*\n\s+Candidate: (.*)$",
                       out, re.M)
    return {name for name, candidate in found if candidate != "(none)"}


def setup_packages(source, setup_args):
    """The packages scripts/setup.sh would install, given setup_args."""
    out = run([os.path.join(source, "scripts/setup.sh")] + setup_args +
              ["--list"])
    return set(out.split())


def check_build_stage(failures, stage, source):
    failures.expect(re.match(r"FROM debian:bookworm AS build$", stage[0],
                             re.I), f"first stage is `{stage[0]}`, expected "
                    "`FROM debian:bookworm AS build`")
    runs = " ".join(instructions(stage, "RUN"))
    setup = re.search(r"scripts/setup\.sh((?: +--[\w-]+)*)", runs)
    if failures.expect(setup,
                       "the build stage does not run scripts/setup.sh"):
        installed = setup_packages(source, setup.group(1).split())
        for package in sorted(installed & TEST_PACKAGES):
            failures.expect(False, f"the build stage installs {package}, "
                            "which only the tests need")
    failures.expect("--target ponder" in runs,
                    "the build stage does not build only the ponder target")
    build_dir = re.search(r"cmake -S \S+ -B (\S+)", runs)
    failures.expect(build_dir, "the build stage runs no `cmake -S . -B DIR`")
    configure = re.search(r"cmake -S [^&]*", runs)
    failures.expect(configure and
                    "-DPONDER_BUILD_TESTS=OFF" in configure.group(0).split(),
                    "the build stage configures without "
                    "-DPONDER_BUILD_TESTS=OFF")
    return build_dir.group(1) if build_dir else ""


def check_runtime_stage(failures, stage, binary_in_image, ponder):
    failures.expect(re.match(r"FROM debian:bookworm(-slim)?$", stage[0]),
                    f"runtime stage is `{stage[0]}`, expected bookworm")
    copies = instructions(stage, "COPY")
    failures.expect(f"--from=build {binary_in_image} /usr/local/bin/ponder"
                    in copies, f"the runtime stage does not copy "
                    f"{binary_in_image}, where CMake builds ponder")
    users = instructions(stage, "USER")
    failures.expect(users and users[-1].split(":")[0] not in ("root", "0"),
                    "the image does not run as a non-root user")
    entrypoints = instructions(stage, "ENTRYPOINT")
    failures.expect(entrypoints and json.loads(entrypoints[-1]) == ["ponder"],
                    "the entrypoint is not [\"ponder\"]")
    runs = " ".join(instructions(stage, "RUN"))
    install = re.search(r"apt-get install((?: +[\w.+-]+)+)", runs)
    packages = {p for p in (install.group(1).split() if install else [])
                if not p.startswith("-")}
    failures.expect(packages, "the runtime stage installs no packages")
    for package in sorted(packages - archive_packages(packages)):
        failures.expect(False, f"runtime package {package} is not in the "
                        "Debian archive")
    for library, package in sorted(linked_packages(ponder).items()):
        failures.expect(package in packages | BASE_PACKAGES,
                        f"ponder links {library} from package {package}, "
                        "which the runtime stage does not install")


def main():
    args = arguments()
    files = DeployFiles(args.source, args.ponder)
    failures = Failures()
    with open(files.path(DOCKERFILE)) as f:
        text = f.read()
    failures.expect("PONDER_NATIVE=ON" not in text and
                    "march=native" not in text,
                    "the image must be built portably (no -march=native)")
    all_stages = stages(files.path(DOCKERFILE))
    try:
        if failures.expect(len(all_stages) >= 2, "the Dockerfile is not "
                           "multi-stage"):
            build_dir = check_build_stage(failures, all_stages[0],
                                          args.source)
            relative = os.path.relpath(args.ponder, args.build)
            check_runtime_stage(failures, all_stages[-1],
                                f"{build_dir}/{relative}", args.ponder)
        for service in files.compose()["services"].values():
            build = service.get("build", {})
            failures.expect(
                os.path.realpath(build.get("context", "")) ==
                os.path.realpath(args.source) and
                build.get("dockerfile") == DOCKERFILE,
                f"compose does not build {DOCKERFILE} from the top folder")
    except (ToolMissing, RuntimeError) as e:
        failures.expect(False, f"{type(e).__name__}: {e}")
    with open(files.path(".dockerignore")) as f:
        ignored = {line.strip() for line in f}
    for path in (".git", "build", "build-*", "runs", "sweeps"):
        failures.expect(path in ignored, f".dockerignore lacks {path}")
    failures.exit("dockerfile_test")


if __name__ == "__main__":
    main()
