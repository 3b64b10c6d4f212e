"""Reads Ponder's deployment files the way their tools do, for the tests here.

The compose file is rendered by `docker-compose config` and the manifests by
`kubectl kustomize`, so the checks see what a user's tools would run, and
flags are checked against the real binary (`ponder flags SUBCOMMAND`).

    files = DeployFiles(source_dir="/work/main", ponder="build/cli/ponder")
    compose = files.compose()            # docker-compose config, parsed
    errors = files.unknown_flags("learner", ["--bind=tcp://*:5555"])
"""

import argparse
import os
import shutil
import subprocess
import sys

import yaml

# Flags absl itself handles for every subcommand (see cli/main.cc).
ABSEIL_FLAGS = {"help", "helpfull", "helpshort", "version", "flagfile",
                "fromenv", "tryfromenv", "undefok"}

COMPOSE_FILE = "docker/docker-compose.yml"
FLAGFILE = "deploy/experiment.flags"
KUSTOMIZE_DIR = "deploy"


def arguments():
    """The command line every check here takes."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True, help="repository top")
    parser.add_argument("--ponder", required=True, help="the ponder binary")
    parser.add_argument("--build", required=True, help="its CMake build tree")
    return parser.parse_args()


class ToolMissing(Exception):
    """A tool the check needs is not installed; the check fails, naming it."""


class Failures:
    """Collects every failed expectation so one run reports them all."""

    def __init__(self):
        self.messages = []

    def expect(self, condition, message):
        if not condition:
            self.messages.append(message)
        return condition

    def exit(self, name):
        for message in self.messages:
            print(f"FAIL: {message}")
        if self.messages:
            print(f"{name}: {len(self.messages)} failure(s)")
            sys.exit(1)
        print(f"{name}: all checks passed")
        sys.exit(0)


def require_tool(name, why):
    path = shutil.which(name)
    if path is None:
        raise ToolMissing(f"{name} not found on PATH; it is needed to {why}")
    return path


def run(command, env=None, cwd=None):
    """Runs command; returns stdout, or raises with its stderr on failure."""
    result = subprocess.run(command, capture_output=True, text=True, env=env,
                            cwd=cwd)
    if result.returncode != 0:
        raise RuntimeError(f"`{' '.join(command)}` exited {result.returncode}:"
                           f" {result.stderr.strip()}")
    return result.stdout


def flag_name(arg):
    """'--name=value' -> 'name'; None for a positional argument."""
    if len(arg) < 2 or not arg.startswith("-"):
        return None
    return arg.lstrip("-").split("=", 1)[0]


def flagfile_args(path):
    """The flags of an absl flagfile: one per line, '#' starts a comment."""
    with open(path) as f:
        lines = [line.strip() for line in f]
    return [line for line in lines if line and not line.startswith("#")]


def parse_endpoint(url):
    """'tcp://host:port' -> (host, port as int); raises ValueError if not."""
    if not url.startswith("tcp://"):
        raise ValueError(f"endpoint {url!r} is not tcp://HOST:PORT")
    host, _, port = url[len("tcp://"):].rpartition(":")
    if not host or not port.isdigit():
        raise ValueError(f"endpoint {url!r} is not tcp://HOST:PORT")
    return host, int(port)


def flag_value(args, name):
    """The value of the last --name=value in args, or None."""
    value = None
    for arg in args:
        if flag_name(arg) == name and "=" in arg:
            value = arg.split("=", 1)[1]
    return value


class DeployFiles:
    def __init__(self, source_dir, ponder):
        self.source_dir = source_dir
        self.ponder = ponder
        self._flags = {}

    def path(self, relative):
        return os.path.join(self.source_dir, relative)

    def compose(self, optional=False, **variables):
        """`docker-compose config` with only `variables` set, parsed; the
        optional services (those in a profile, e.g. prometheus) only if
        `optional`."""
        require_tool("docker-compose", "validate docker/docker-compose.yml "
                     "(scripts/setup.sh installs it)")
        env = {k: v for k, v in os.environ.items()
               if k not in ("ACTORS", "RUN_NAME", "PONDER_IMAGE")
               and not k.startswith("COMPOSE_")}
        env.update(variables)
        out = run(["docker-compose", "-f", self.path(COMPOSE_FILE), "config"],
                  env=env)
        rendered = yaml.safe_load(out)
        if not optional:
            rendered["services"] = {
                name: service for name, service in rendered["services"].items()
                if "profiles" not in service}
        return rendered

    def kustomize(self, directory=None):
        """`kubectl kustomize` of deploy/ (or `directory`), parsed."""
        require_tool("kubectl", "render deploy/ with kustomize")
        out = run(["kubectl", "kustomize", directory or self.path(
            KUSTOMIZE_DIR)])
        return [doc for doc in yaml.safe_load_all(out) if doc]

    def flags(self, subcommand):
        """The flags `ponder SUBCOMMAND` accepts, from the binary itself."""
        if subcommand not in self._flags:
            out = run([self.ponder, "flags", subcommand])
            self._flags[subcommand] = set(out.split())
        return self._flags[subcommand]

    def unknown_flags(self, subcommand, args):
        """The flags in args that `ponder SUBCOMMAND` would refuse."""
        accepted = self.flags(subcommand) | ABSEIL_FLAGS
        unknown = []
        for arg in args:
            if arg == "--":
                break
            name = flag_name(arg)
            if name is None or name in accepted:
                continue
            if name.startswith("no") and name[2:] in accepted:
                continue  # --noflag negates a boolean flag
            unknown.append(name)
        return unknown

    def check_command(self, failures, where, args, flagfiles):
        """Checks one ponder invocation: args[0] is the subcommand.

        flagfiles maps a --flagfile path as the container sees it to the
        repository file mounted there; every flag in that file must be one
        the subcommand accepts, like the flags on the command line.
        """
        if not failures.expect(bool(args), f"{where}: empty ponder command"):
            return
        subcommand = args[0]
        try:
            self.flags(subcommand)
        except RuntimeError as e:
            failures.expect(False, f"{where}: unknown subcommand: {e}")
            return
        unknown = self.unknown_flags(subcommand, args[1:])
        failures.expect(not unknown, f"{where}: `ponder {subcommand}` has no "
                        f"flag(s) {', '.join('--' + u for u in unknown)}")
        path = flag_value(args, "flagfile")
        if path is None:
            return
        if not failures.expect(path in flagfiles, f"{where}: --flagfile={path} "
                               f"is not where {FLAGFILE} is mounted "
                               f"({', '.join(flagfiles) or 'nowhere'})"):
            return
        unknown = self.unknown_flags(subcommand,
                                     flagfile_args(flagfiles[path]))
        failures.expect(not unknown, f"{where}: {FLAGFILE} sets flag(s) "
                        f"{', '.join('--' + u for u in unknown)} that "
                        f"`ponder {subcommand}` does not accept")


def check_keys(failures, learner, peers, key_of, keys_in):
    """Checks the CURVE keys of one deployment's ponder commands.

    learner is (where, args) of the learner, peers the same for every actor
    and probe. key_of(path) names the key pair a file mounted at path
    belongs to (None if there is none), keys_in(directory) the pairs whose
    public keys that directory holds. The learner must use its own secret
    key and admit every peer's key; every peer must hold such a key and the
    learner's public key; nobody may say --insecure.
    """
    where, args = learner
    key = flag_value(args, "curve_key") or ""
    authorized = flag_value(args, "authorized_keys")
    pair = key_of(key) if key.endswith(".key") else None
    failures.expect(pair, f"{where}: --curve_key={key or '(none)'} is not a "
                    "mounted secret key")
    admitted = keys_in(authorized) if authorized else set()
    failures.expect(admitted, f"{where}: --authorized_keys="
                    f"{authorized or '(none)'} holds no mounted public key")
    for where, args in [learner] + list(peers):
        failures.expect(flag_value(args, "insecure") is None and
                        "--insecure" not in args and
                        "--noinsecure" not in args,
                        f"{where}: says --insecure")
    for where, args in peers:
        own = flag_value(args, "curve_key") or ""
        theirs = flag_value(args, "learner_key") or ""
        failures.expect(own.endswith(".key") and key_of(own) in admitted,
                        f"{where}: --curve_key={own or '(none)'} is not a key "
                        "the learner admits")
        failures.expect(theirs.endswith(".pub") and pair is not None and
                        key_of(theirs) == pair,
                        f"{where}: --learner_key={theirs or '(none)'} is not "
                        "the learner's public key")
