"""Checks the Kubernetes manifests `ponder sweep --emit=k8s` writes, offline.

Emits a small sweep with the real binary, renders both kustomizations with
`kubectl kustomize` and checks: one Indexed Job whose completions are the
grid's runs (as sweep.json, written beside it, counts them) and whose
parallelism is --parallel; every pod runs `ponder sweep --only_index=env`
with flags the binary accepts, JOB_COMPLETION_INDEX from the pod's index,
and --out on the ReadWriteMany claim mounted there; the aggregation Job
reads the same claim at the same path; resources, a non-root user and a
grace period everywhere; the image that of deploy/.

    sweep_job_test.py --source=REPO --ponder=BUILD/cli/ponder --build=BUILD
"""

import json
import os
import subprocess
import tempfile

from deploy_files import (DeployFiles, Failures, ToolMissing, arguments,
                          flag_value)

SWEEP_FLAGS = ["--env=cartpole", "--n_mcts=1,4,16", "--seeds=3",
               "--budget=2s", "--budget_kind=modeled", "--parallel=5"]


def grid_runs(spec):
    """The number of runs of sweep.json's grid (experiment/sweep_config.h)."""
    per_rule = {"paper": 1}
    return sum(per_rule.get(rule, len(spec["n_mcts"])) * spec["seeds"]
               for rule in spec.get("planning", ["fixed"]))


def only(failures, objects, kind):
    found = [o for o in objects if o.get("kind") == kind]
    failures.expect(len(found) == 1, f"{len(found)} {kind}s rendered, "
                    "expected one")
    return found[0] if found else None


def check_pod(failures, job, claim_paths):
    """Pod-level checks; returns {container name: (args, mounts)}."""
    where = f"Job {job['metadata']['name']}"
    spec = job["spec"]["template"]["spec"]
    failures.expect(spec.get("terminationGracePeriodSeconds", 0) > 0,
                    f"{where}: no terminationGracePeriodSeconds")
    failures.expect(spec.get("securityContext", {}).get("runAsNonRoot"),
                    f"{where}: does not require a non-root user")
    claims = {v["name"]: v["persistentVolumeClaim"]["claimName"]
              for v in spec.get("volumes", []) if "persistentVolumeClaim" in v}
    containers = {}
    for c in spec["containers"]:
        resources = c.get("resources", {})
        for kind in ("requests", "limits"):
            failures.expect({"cpu", "memory"} <= set(resources.get(kind, {})),
                            f"{where} {c['name']}: resources.{kind} must set "
                            "cpu and memory")
        mounts = {m["mountPath"]: claims.get(m["name"])
                  for m in c.get("volumeMounts", [])}
        for path, claim in mounts.items():
            if claim is not None:
                claim_paths.setdefault(claim, set()).add(path)
        containers[c["name"]] = (c, mounts)
    return containers


def main():
    args = arguments()
    files = DeployFiles(args.source, args.ponder)
    failures = Failures()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "k8s")
            emitted = subprocess.run(
                [args.ponder, "sweep", "--emit=k8s", "--out=" + out]
                + SWEEP_FLAGS, capture_output=True, text=True)
            if not failures.expect(emitted.returncode == 0, "--emit=k8s "
                                   f"exited {emitted.returncode}: "
                                   f"{emitted.stderr.strip()}"):
                failures.exit("sweep_job_test")
            with open(os.path.join(out, "sweep.json")) as f:
                spec = json.load(f)
            failures.expect(not os.path.exists(os.path.join(out, "runs")),
                            "--emit=k8s ran something")
            sweep = files.kustomize(out)
            aggregate = files.kustomize(os.path.join(out, "aggregate"))
        image = {c["image"] for o in files.kustomize() if "template" in
                 o.get("spec", {}) for c in
                 o["spec"]["template"]["spec"]["containers"]}

        claim = only(failures, sweep, "PersistentVolumeClaim")
        job = only(failures, sweep, "Job")
        failures.expect("ReadWriteMany" in claim["spec"]["accessModes"],
                        "the sweep claim is not ReadWriteMany: pods on "
                        "different nodes share it")
        failures.expect(job["spec"].get("completionMode") == "Indexed",
                        "the sweep Job is not Indexed")
        failures.expect(job["spec"].get("completions") == grid_runs(spec) ==
                        9, f"completions {job['spec'].get('completions')}, "
                        f"the grid has {grid_runs(spec)} runs")
        failures.expect(job["spec"].get("parallelism") == 5,
                        "parallelism is not --parallel's 5")
        claim_paths = {}
        for name, jobs in (("sweep", [job]),
                           ("aggregate", [only(failures, aggregate, "Job")])):
            for each in jobs:
                for cname, (c, mounts) in check_pod(failures, each,
                                                    claim_paths).items():
                    failures.expect(c["image"] in image, f"{cname} runs "
                                    f"{c['image']}, deploy/ runs {image}")
                    ponder = c.get("args") if "command" not in c else None
                    if ponder is None:
                        continue
                    files.check_command(failures, f"{name} {cname}", ponder,
                                        {})
                    sweep_dir = (flag_value(ponder, "out") or
                                 flag_value(ponder, "aggregate"))
                    failures.expect(mounts.get(sweep_dir) == claim["metadata"]
                                    ["name"], f"{name} {cname}: its sweep "
                                    f"directory {sweep_dir} is not the claim")
                    if name == "sweep":
                        failures.expect(flag_value(ponder, "only_index") ==
                                        "env", "pods do not take their index "
                                        "from JOB_COMPLETION_INDEX")
                        env = {e["name"]: e for e in c.get("env", [])}
                        failures.expect(
                            "job-completion-index" in json.dumps(
                                env.get("JOB_COMPLETION_INDEX", {})),
                            "JOB_COMPLETION_INDEX is not the pod's index")
                        for flag in ("n_mcts", "seeds", "budget"):
                            failures.expect(flag_value(ponder, flag) is not
                                            None, f"pods lack --{flag}")
        failures.expect(len(claim_paths.get(claim["metadata"]["name"], ()))
                        == 1, f"the claim is mounted at {claim_paths}: runs "
                        "and aggregation must see one sweep directory")
    except (ToolMissing, RuntimeError, KeyError, ValueError) as e:
        failures.expect(False, f"{type(e).__name__}: {e}")
    failures.exit("sweep_job_test")


if __name__ == "__main__":
    main()
