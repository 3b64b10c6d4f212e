"""Checks docker/docker-compose.yml as docker-compose itself reads it.

`docker-compose config` must accept the file; then the rendered services are
checked: every ponder command and health check uses only flags the binary
accepts (the shared flagfile included), actors reach the learner by its
service name on the port it binds, ACTORS sets both the learner's --actors
and the actor scale, and the run directory is on a named volume. The
one-shot `keys` service's script is run, with the real binary, into a
temporary folder standing for its volume (twice: a second `up` must keep the
keys); every learner, actor and health check command must then use the key
files it made, with the learner admitting the actors' key, and no --insecure.

    compose_test.py --source=REPO --ponder=BUILD/cli/ponder --build=BUILD
"""

import glob
import os
import subprocess
import tempfile

import yaml

from deploy_files import (FLAGFILE, DeployFiles, Failures, ToolMissing,
                          arguments, check_keys, flag_value, parse_endpoint)

PONDER_SERVICES = ("learner", "actor")


def volumes(service):
    """The service's mounts as (source, target) pairs."""
    pairs = []
    for volume in service.get("volumes", []):
        if isinstance(volume, dict):
            pairs.append((volume.get("source", ""), volume.get("target", "")))
        else:
            parts = volume.split(":")
            pairs.append((parts[0], parts[1] if len(parts) > 1 else parts[0]))
    return pairs


def mounted_flagfiles(files, service):
    """{path in the container: repository file} for the mounted flagfile."""
    flagfile = os.path.realpath(files.path(FLAGFILE))
    return {target: flagfile for source, target in volumes(service)
            if os.path.realpath(source) == flagfile}


def health_command(service):
    """The health check's ponder arguments (after CMD ponder), or None."""
    test = service.get("healthcheck", {}).get("test", [])
    if len(test) >= 3 and test[0] == "CMD" and test[1] == "ponder":
        return test[2:]
    return None


def check_services(failures, files, services):
    for name in PONDER_SERVICES:
        service = services[name]
        where = f"compose service {name}"
        command = service.get("command", [])
        failures.expect(isinstance(command, list) and command,
                        f"{where}: command must be a list (exec form)")
        flagfiles = mounted_flagfiles(files, service)
        failures.expect(flagfiles, f"{where}: does not mount {FLAGFILE}")
        failures.expect(flag_value(command, "flagfile") in flagfiles,
                        f"{where}: does not read the mounted {FLAGFILE}")
        files.check_command(failures, f"{where} command", command, flagfiles)
        probe = health_command(service)
        if failures.expect(probe and probe[0] == "probe",
                           f"{where}: health check is not `ponder probe`"):
            files.check_command(failures, f"{where} healthcheck", probe, {})
        failures.expect("stop_grace_period" in service,
                        f"{where}: no stop_grace_period")
        failures.expect(service.get("init") is True,
                        f"{where}: no init process to forward SIGTERM")


def check_learner_and_actor(failures, compose):
    services = compose["services"]
    learner, actor = services["learner"], services["actor"]
    bind = flag_value(learner["command"], "bind")
    connect = flag_value(actor["command"], "connect")
    try:
        _, port = parse_endpoint(bind or "")
        actor_host, actor_port = parse_endpoint(connect or "")
    except ValueError as e:
        failures.expect(False, f"compose: {e}")
        return
    failures.expect((actor_host, actor_port) == ("learner", port),
                    f"compose: actors connect to {connect}, not to the "
                    f"learner service on its port {port}")
    failures.expect(flag_value(health_command(learner) or [], "connect") ==
                    f"tcp://127.0.0.1:{port}",
                    "compose: the learner's health check does not probe "
                    "its own port")
    failures.expect(flag_value(health_command(actor) or [], "connect") ==
                    connect, "compose: the actors' health check does not "
                    "probe the endpoint they connect to")
    failures.expect("container_name" not in actor and "ports" not in actor,
                    "compose: the actor service cannot scale with a "
                    "container_name or published ports")
    out = flag_value(learner["command"], "out") or ""
    named = {target: source for source, target in volumes(learner)
             if source in compose.get("volumes", {})}
    failures.expect(any(out.startswith(target.rstrip("/") + "/")
                        for target in named),
                    f"compose: the learner's --out={out} is not on a named "
                    f"volume ({', '.join(named) or 'none mounted'})")


def check_actor_count(failures, compose, expected):
    learner = compose["services"]["learner"]
    actor = compose["services"]["actor"]
    actors = flag_value(learner["command"], "actors")
    failures.expect(actors == str(actor.get("scale")),
                    f"compose: learner --actors={actors} but the actor "
                    f"service scales to {actor.get('scale')}")
    if expected is not None:
        failures.expect(actors == str(expected),
                        f"compose: ACTORS={expected} gives --actors={actors}")


def run_keys_service(failures, files, keys, folder):
    """Runs the keys service's script with /keys standing for `folder`."""
    mounts = [target for source, target in volumes(keys) if source == "keys"]
    if not failures.expect(mounts, "compose service keys: does not mount "
                           "the keys volume"):
        return None
    entrypoint, command = keys.get("entrypoint", []), keys.get("command", [])
    if not failures.expect(entrypoint[:1] == ["sh"] and len(command) == 1,
                           "compose service keys: expected `sh -ec SCRIPT`"):
        return None
    script = command[0].replace(mounts[0], folder)
    ponder_dir = os.path.dirname(os.path.abspath(files.ponder))
    env = dict(os.environ, PATH=ponder_dir + os.pathsep + os.environ["PATH"])
    for attempt in ("first", "second"):
        result = subprocess.run(entrypoint + [script], env=env,
                                capture_output=True, text=True)
        failures.expect(result.returncode == 0, f"compose service keys: the "
                        f"{attempt} run failed: {result.stderr.strip()}")
    return mounts[0]


def check_compose_keys(failures, files, compose):
    services = compose["services"]
    with tempfile.TemporaryDirectory() as folder:
        mount = run_keys_service(failures, files, services["keys"], folder)
        if mount is None:
            return
        for name in PONDER_SERVICES:
            failures.expect(("keys", mount) in volumes(services[name]),
                            f"compose service {name}: does not mount the "
                            f"keys volume at {mount}")
        prefix = mount.rstrip("/") + "/"

        def local(path):
            """A container path as the file keys made in folder, or None."""
            if not path or not path.startswith(prefix):
                return None
            made = os.path.join(folder, path[len(prefix):])
            return made if os.path.exists(made) else None

        def read(path):
            with open(path) as f:
                return f.read().strip()

        def key_of(path):
            """A pair is named by its public key, beside its secret one."""
            made = local(path)
            if made is None:
                return None
            return read(os.path.splitext(made)[0] + ".pub")

        def keys_in(directory):
            made = local(directory)
            if made is None or not os.path.isdir(made):
                return set()
            return {read(p) for p in glob.glob(os.path.join(made, "*.pub"))}

        learner = services["learner"]["command"]
        peers = [("compose service actor command",
                  services["actor"]["command"])]
        peers += [(f"compose service {name} healthcheck",
                   health_command(services[name]) or [])
                  for name in PONDER_SERVICES]
        check_keys(failures, ("compose service learner command", learner),
                   peers, key_of, keys_in)


def check_prometheus(failures, files, compose):
    """The optional prometheus service (profile metrics) scrapes the port the
    learner serves its metrics on, with the repository's configuration."""
    service = files.compose(optional=True)["services"].get("prometheus")
    if not failures.expect(service and service.get("profiles") == ["metrics"],
                           "compose has no prometheus service in profile "
                           "metrics"):
        return
    mounts = dict(volumes(service))
    config = os.path.realpath(files.path("deploy/prometheus.yml"))
    failures.expect(any(os.path.realpath(source) == config and
                        target == "/etc/prometheus/prometheus.yml"
                        for source, target in mounts.items()),
                    "the prometheus service does not mount deploy/prometheus.yml")
    with open(config) as f:
        scraped = yaml.safe_load(f)
    targets = [t for job in scraped["scrape_configs"]
               for c in job["static_configs"] for t in c["targets"]]
    bind = flag_value(compose["services"]["learner"]["command"],
                      "metrics_bind") or ""
    failures.expect(targets == ["learner:" + bind.rsplit(":", 1)[-1]],
                    f"prometheus scrapes {targets}, the learner serves its "
                    f"metrics at --metrics_bind={bind}")


def main():
    args = arguments()
    files = DeployFiles(args.source, args.ponder)
    failures = Failures()
    try:
        compose = files.compose()
        scaled = files.compose(ACTORS="3")
        failures.expect(set(compose["services"]) ==
                        {"keys", "learner", "actor"},
                        f"compose: services are {sorted(compose['services'])}"
                        ", expected keys, learner and actor")
        check_services(failures, files, compose["services"])
        check_compose_keys(failures, files, compose)
        check_learner_and_actor(failures, compose)
        check_actor_count(failures, compose, None)
        check_actor_count(failures, scaled, 3)
        check_prometheus(failures, files, compose)
        # The flag check must have teeth: a made-up flag is refused.
        failures.expect(
            files.unknown_flags("actor", ["--connect=x", "--no_such_flag=1"])
            == ["no_such_flag"], "the flag check missed an unknown flag")
    except (ToolMissing, RuntimeError, KeyError) as e:
        failures.expect(False, f"{type(e).__name__}: {e}")
    failures.exit("compose_test")


if __name__ == "__main__":
    main()
