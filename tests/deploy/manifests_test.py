"""Checks the Kubernetes manifests in deploy/ offline.

Every YAML file parses; `kubectl kustomize deploy/` renders; the rendered
objects form one experiment (a single learner pod behind a Service, its run
directory on a claimed volume, an actors Deployment whose replica count is
the learner's --actors, the shared flagfile as a ConfigMap, resources, probes
and a grace period everywhere); every ponder command and probe uses only
flags the binary accepts; every learner, actor and probe command uses CURVE
keys mounted from the Secret deploy/README.md makes with `ponder keygen`
(the learner admitting the actors' key, never readable by other users, no
--insecure); and image, port, flagfile and run directory agree with
docker/docker-compose.yml.

    manifests_test.py --source=REPO --ponder=BUILD/cli/ponder --build=BUILD
"""

import glob
import os
import re
import shutil
import tempfile

import yaml

from deploy_files import (COMPOSE_FILE, FLAGFILE, KUSTOMIZE_DIR, DeployFiles,
                          Failures, ToolMissing, arguments, check_keys,
                          flag_value, parse_endpoint)

LEARNER_KINDS = ("Job", "Deployment", "StatefulSet")


def find(objects, kind, name=None):
    return [o for o in objects if o.get("kind") == kind
            and (name is None or o["metadata"]["name"] == name)]


def pod_spec(workload):
    return workload["spec"]["template"]["spec"]


def ponder_args(container):
    """The subcommand and flags a container runs, or None if not ponder."""
    command = container.get("command")
    if command is None:  # the image's entrypoint is ponder
        return list(container.get("args", []))
    if command[0] == "ponder":
        return command[1:] + list(container.get("args", []))
    return None


def probe_args(probe):
    command = (probe or {}).get("exec", {}).get("command", [])
    return command[1:] if command[:2] == ["ponder", "probe"] else None


def mounted_flagfiles(failures, files, objects, spec, container):
    """{path in the container: repository file} via ConfigMap volumes."""
    with open(files.path(FLAGFILE)) as f:
        wanted = f.read()
    config_volumes = {v["name"]: v["configMap"]["name"]
                      for v in spec.get("volumes", []) if "configMap" in v}
    mounted = {}
    for mount in container.get("volumeMounts", []):
        config = config_volumes.get(mount["name"])
        for config_map in find(objects, "ConfigMap", config):
            for key, text in config_map.get("data", {}).items():
                path = os.path.join(mount["mountPath"], key)
                if failures.expect(text == wanted, f"ConfigMap {config}: "
                                   f"{key} differs from {FLAGFILE}"):
                    mounted[path] = files.path(FLAGFILE)
    return mounted


def check_pod(failures, files, objects, workload):
    where = f"{workload['kind']} {workload['metadata']['name']}"
    spec = pod_spec(workload)
    failures.expect(spec.get("terminationGracePeriodSeconds", 0) > 0,
                    f"{where}: no terminationGracePeriodSeconds")
    failures.expect(spec.get("securityContext", {}).get("runAsNonRoot"),
                    f"{where}: does not require a non-root user")
    for container in spec["containers"]:
        here = f"{where} container {container['name']}"
        resources = container.get("resources", {})
        for kind in ("requests", "limits"):
            failures.expect(
                {"cpu", "memory"} <= set(resources.get(kind, {})),
                f"{here}: resources.{kind} must set cpu and memory")
        args = ponder_args(container)
        if args is None:
            continue
        flagfiles = mounted_flagfiles(failures, files, objects, spec,
                                      container)
        failures.expect(flag_value(args, "flagfile") in flagfiles,
                        f"{here}: does not read {FLAGFILE} from its ConfigMap")
        files.check_command(failures, here, args, flagfiles)
        for kind in ("readinessProbe", "livenessProbe"):
            probe = probe_args(container.get(kind))
            if probe is not None:
                files.check_command(failures, f"{here} {kind}",
                                    ["probe"] + probe, {})


def container(workload, subcommand):
    for c in pod_spec(workload)["containers"]:
        args = ponder_args(c)
        if args and args[0] == subcommand:
            return c
    raise KeyError(f"{workload['metadata']['name']} runs no `ponder "
                   f"{subcommand}` container")


def learner_workload(failures, objects):
    learners = [o for kind in LEARNER_KINDS for o in find(objects, kind)
                if any((ponder_args(c) or [""])[0] == "learner"
                       for c in pod_spec(o)["containers"])]
    if not failures.expect(len(learners) == 1, f"{len(learners)} learner "
                           "workloads rendered, expected exactly one"):
        raise KeyError("no single learner")
    learner = learners[0]
    spec = learner["spec"]
    if learner["kind"] == "Job":
        single = spec.get("parallelism", 1) == 1 and spec.get(
            "completions", 1) == 1
    else:
        single = spec.get("replicas", 1) == 1 and (
            learner["kind"] == "StatefulSet" or
            spec.get("strategy", {}).get("type") == "Recreate")
    failures.expect(single, f"{learner['kind']} learner may run more than one"
                    " pod at a time")
    return learner


def check_experiment(failures, objects):
    """The learner, its Service and volume, the actors; returns a summary."""
    learner = learner_workload(failures, objects)
    actors = find(objects, "Deployment", "actors")
    if not failures.expect(len(actors) == 1, "no actors Deployment"):
        raise KeyError("actors")
    actors = actors[0]
    learner_c, actor_c = container(learner, "learner"), container(
        actors, "actor")
    learner_args, actor_args = ponder_args(learner_c), ponder_args(actor_c)

    failures.expect(flag_value(learner_args, "actors") ==
                    str(actors["spec"].get("replicas")),
                    f"learner --actors={flag_value(learner_args, 'actors')} "
                    f"but the actors Deployment has "
                    f"{actors['spec'].get('replicas')} replicas")

    # A restarted learner (a crash, a preempted pod) continues its run.
    failures.expect("--resume" in learner_args,
                    "the learner lacks --resume: a restart would refuse its "
                    "own run directory")
    failures.expect(pod_spec(learner).get("restartPolicy") == "OnFailure",
                    "the learner pod is not restarted on failure")

    _, port = parse_endpoint(flag_value(learner_args, "bind") or "")
    host, actor_port = parse_endpoint(flag_value(actor_args, "connect") or "")
    services = find(objects, "Service", host.split(".")[0])
    if failures.expect(services, f"actors connect to {host}, which is no "
                       "Service"):
        service = services[0]["spec"]
        labels = learner["spec"]["template"]["metadata"]["labels"]
        actor_labels = actors["spec"]["template"]["metadata"]["labels"]
        selector = service.get("selector", {}).items()
        failures.expect(selector <= labels.items(),
                        f"Service {host} does not select the learner pod")
        failures.expect(not selector <= actor_labels.items(),
                        f"Service {host} also selects the actor pods")
        ports = [p for p in service["ports"] if p["port"] == actor_port]
        if failures.expect(ports, f"Service {host} has no port {actor_port}"):
            target = ports[0].get("targetPort", actor_port)
            container_ports = {p.get("name"): p["containerPort"]
                               for p in learner_c.get("ports", [])}
            failures.expect(container_ports.get(target, target) == port,
                            f"Service {host}:{actor_port} reaches port "
                            f"{container_ports.get(target, target)}, the "
                            f"learner binds {port}")

    failures.expect(
        flag_value(probe_args(learner_c.get("readinessProbe")) or [],
                   "connect") == f"tcp://127.0.0.1:{port}",
        "the learner's readiness probe does not probe its own port")
    failures.expect(probe_args(learner_c.get("livenessProbe")) is not None,
                    "the learner has no `ponder probe` liveness probe")
    failures.expect(
        flag_value(probe_args(actor_c.get("readinessProbe")) or [],
                   "connect") == flag_value(actor_args, "connect"),
        "the actors' readiness probe does not probe their learner")

    out = flag_value(learner_args, "out") or ""
    claims = {v["name"]: v["persistentVolumeClaim"]["claimName"]
              for v in pod_spec(learner).get("volumes", [])
              if "persistentVolumeClaim" in v}
    run_mounts = [m["mountPath"] for m in learner_c.get("volumeMounts", [])
                  if m["name"] in claims and
                  out.startswith(m["mountPath"].rstrip("/") + "/")]
    failures.expect(run_mounts, f"the learner's --out={out} is not on a "
                    "PersistentVolumeClaim")
    for claim in claims.values():
        failures.expect(find(objects, "PersistentVolumeClaim", claim),
                        f"PersistentVolumeClaim {claim} is not rendered")
    return {"image": {c["image"] for w in (learner, actors)
                      for c in pod_spec(w)["containers"]},
            "port": port, "flagfile": flag_value(learner_args, "flagfile"),
            "out": out, "workloads": (learner, actors)}


def documented_keys(failures, files):
    """The Secret's name and entries as deploy/README.md makes them."""
    with open(files.path("deploy/README.md")) as f:
        readme = f.read()
    secrets = re.findall(r"kubectl create secret generic (\S+)", readme)
    names = re.findall(r"ponder keygen --out=keys --name=(\S+)", readme)
    failures.expect(secrets and names, "deploy/README.md does not make the "
                    "keys Secret with `ponder keygen` and `kubectl create "
                    "secret generic`")
    return (secrets[0] if secrets else None,
            {name + suffix for name in names for suffix in (".key", ".pub")})


def secret_files(failures, workload, container, secret, entries):
    """{path in the container: Secret entry} for the keys Secret."""
    where = f"{workload['metadata']['name']} container {container['name']}"
    volumes = {}
    for volume in pod_spec(workload).get("volumes", []):
        source = volume.get("secret")
        if not source or source.get("secretName") != secret:
            continue
        mode = source.get("defaultMode", 0o644)
        failures.expect(mode & 0o007 == 0, f"{where}: Secret {secret} is "
                        f"mounted with mode {mode:o}, readable by others")
        items = source.get("items", [])
        failures.expect(items, f"{where}: mounts all of Secret {secret}; "
                        "list the entries it needs")
        for item in items:
            failures.expect(item["key"] in entries, f"{where}: Secret "
                            f"{secret} has no entry {item['key']} (made: "
                            f"{', '.join(sorted(entries))})")
        volumes[volume["name"]] = items
    files = {}
    for mount in container.get("volumeMounts", []):
        for item in volumes.get(mount["name"], []):
            files[os.path.join(mount["mountPath"], item["path"])] = item["key"]
    return files


def check_manifest_keys(failures, files, workloads):
    learner, actors = workloads
    secret, entries = documented_keys(failures, files)
    mounted = {}
    commands = []
    for workload, subcommand in ((learner, "learner"), (actors, "actor")):
        c = container(workload, subcommand)
        for path, entry in secret_files(failures, workload, c, secret,
                                        entries).items():
            failures.expect(mounted.setdefault(path, entry) == entry,
                            f"{path} is {mounted[path]} in one pod and "
                            f"{entry} in another")
        where = f"{workload['metadata']['name']} container {c['name']}"
        commands.append((where, ponder_args(c)[1:]))
        for kind in ("readinessProbe", "livenessProbe"):
            if probe_args(c.get(kind)) is not None:
                commands.append((f"{where} {kind}", probe_args(c.get(kind))))

    def key_of(path):
        entry = mounted.get(path, "")
        if os.path.splitext(entry)[1] != os.path.splitext(path)[1]:
            return None
        return os.path.splitext(entry)[0]

    def keys_in(directory):
        return {key_of(path) for path in mounted
                if os.path.dirname(path) == directory.rstrip("/") and
                path.endswith(".pub")} - {None}

    check_keys(failures, commands[0], commands[1:], key_of, keys_in)


def check_replica_setting(failures, files, count):
    """Changing the one actor count in kustomization.yaml moves both."""
    with tempfile.TemporaryDirectory() as tmp:
        copy = os.path.join(tmp, "deploy")
        shutil.copytree(files.path(KUSTOMIZE_DIR), copy)
        path = os.path.join(copy, "kustomization.yaml")
        with open(path) as f:
            kustomization = yaml.safe_load(f)
        for replicas in kustomization.get("replicas", []):
            if replicas["name"] == "actors":
                replicas["count"] = count
        with open(path, "w") as f:
            yaml.safe_dump(kustomization, f)
        objects = files.kustomize(copy)
    learner = learner_workload(failures, objects)
    actors = find(objects, "Deployment", "actors")[0]
    got = (flag_value(ponder_args(container(learner, "learner")), "actors"),
           actors["spec"].get("replicas"))
    failures.expect(got == (str(count), count), f"setting {count} actors in "
                    f"kustomization.yaml gives --actors={got[0]} and "
                    f"{got[1]} replicas")


def check_metrics_annotations(failures, objects):
    """The learner's pod carries the usual scrape annotations, at the port of
    its --metrics_bind."""
    learner = learner_workload(failures, objects)
    annotations = learner["spec"]["template"]["metadata"].get(
        "annotations", {})
    bind = flag_value(ponder_args(container(learner, "learner")),
                      "metrics_bind") or ""
    failures.expect(annotations.get("prometheus.io/scrape") == "true" and
                    annotations.get("prometheus.io/path") == "/metrics" and
                    annotations.get("prometheus.io/port") ==
                    bind.rsplit(":", 1)[-1],
                    f"the learner pod's scrape annotations {annotations} do "
                    f"not match its --metrics_bind={bind}")


def check_agrees_with_compose(failures, files, k8s):
    services = files.compose()["services"]
    learner = services["learner"]["command"]
    images = {s["image"] for s in services.values()} | k8s["image"]
    failures.expect(len(images) == 1, f"compose and Kubernetes use different "
                    f"images: {sorted(images)}")
    _, port = parse_endpoint(flag_value(learner, "bind") or "")
    failures.expect(port == k8s["port"], f"compose's learner binds {port}, "
                    f"Kubernetes' {k8s['port']}")
    for name, key in (("flagfile", "flagfile"), ("out", "out")):
        failures.expect(flag_value(learner, name) == k8s[key],
                        f"compose's learner --{name}="
                        f"{flag_value(learner, name)}, Kubernetes' {k8s[key]}")


def main():
    args = arguments()
    files = DeployFiles(args.source, args.ponder)
    failures = Failures()
    for path in sorted(glob.glob(files.path("deploy/**/*.yaml"),
                                 recursive=True)) + [files.path(COMPOSE_FILE)]:
        try:
            with open(path) as f:
                list(yaml.safe_load_all(f))
        except yaml.YAMLError as e:
            failures.expect(False, f"{path} does not parse: {e}")
    try:
        objects = files.kustomize()
        k8s = check_experiment(failures, objects)
        for workload in k8s["workloads"]:
            check_pod(failures, files, objects, workload)
        check_manifest_keys(failures, files, k8s["workloads"])
        check_replica_setting(failures, files, 5)
        check_agrees_with_compose(failures, files, k8s)
        check_metrics_annotations(failures, objects)
        failures.expect(
            files.unknown_flags("probe", ["--timeout=1s", "--no_such_flag"])
            == ["no_such_flag"], "the flag check missed an unknown flag")
    except (ToolMissing, RuntimeError, KeyError, ValueError) as e:
        failures.expect(False, f"{type(e).__name__}: {e}")
    failures.exit("manifests_test")


if __name__ == "__main__":
    main()
