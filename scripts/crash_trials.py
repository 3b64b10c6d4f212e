#!/usr/bin/env python3
"""kill -9 at random times: an actor of a running `ponder run`, or its learner
(then `ponder run --resume`). Prints one line per trial and a summary; exits
1 if any trial breaks a rule:
  - the run completes (summary.json finished);
  - no (actor, episode) appears twice in episodes.csv;
  - the budget charged (budget.json elapsed_s) is the configured budget
    within the usual overshoot (1 s here).

  scripts/crash_trials.py --ponder build/cli/ponder --trials 20 --what actor
  scripts/crash_trials.py --ponder build/cli/ponder --trials 20 --what learner
"""
import argparse
import csv
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

BUDGET_S = 6.0
OVERSHOOT_S = 1.0


def learner_pid(run_dir):
    try:
        with open(os.path.join(run_dir, "progress.json")) as f:
            return json.load(f)["pid"]
    except (OSError, ValueError, KeyError):
        return None


def child_pids(parent):
    out = subprocess.run(["pgrep", "-P", str(parent)], capture_output=True,
                         text=True).stdout.split()
    return [int(p) for p in out]


def check(run_dir):
    problems = []
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    if not summary.get("finished"):
        problems.append("not finished")
    with open(os.path.join(run_dir, "budget.json")) as f:
        elapsed = json.load(f)["elapsed_s"]
    if not BUDGET_S - 0.01 <= elapsed <= BUDGET_S + OVERSHOOT_S:
        problems.append(f"elapsed {elapsed:.3f} s")
    seen = set()
    with open(os.path.join(run_dir, "episodes.csv")) as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        key = (row["actor"], row["episode"])
        if key in seen:
            problems.append(f"episode {key} twice")
        seen.add(key)
    return problems, len(rows), elapsed, summary.get("departures", 0)


def trial(ponder, what, seed, work):
    rng = random.Random(seed)
    run_dir = os.path.join(work, f"{what}-{seed}")
    args = [ponder, "run", f"--out={run_dir}", f"--budget={BUDGET_S}s",
            "--actors=2", "--checkpoint_every=1s", f"--seed={seed}"]
    if what == "actor":
        args.append("--restart_actors=1")
    log = open(os.path.join(work, f"{what}-{seed}.log"), "w")
    run = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)
    kill_at = rng.uniform(1.0, BUDGET_S - 1.0)
    while learner_pid(run_dir) is None and run.poll() is None:
        time.sleep(0.05)
    time.sleep(kill_at)
    learner = learner_pid(run_dir)
    if what == "actor":
        actors = [p for p in child_pids(run.pid) if p != learner]
        os.kill(rng.choice(actors), signal.SIGKILL)
        code = run.wait(timeout=120)
    else:
        os.kill(learner, signal.SIGKILL)
        run.wait(timeout=120)
        resumed = subprocess.run([ponder, "run", "--resume", f"--out={run_dir}"],
                                 stdout=log, stderr=subprocess.STDOUT,
                                 timeout=120)
        code = resumed.returncode
    problems, rows, elapsed, departures = check(run_dir)
    if code != 0:
        problems.append(f"exit {code}")
    print(f"{what} trial {seed}: killed at {kill_at:.2f} s, exit {code}, "
          f"{rows} episodes, elapsed {elapsed:.3f} s, departures {departures}"
          + (f"  PROBLEMS: {problems}" if problems else ""), flush=True)
    return not problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ponder", required=True)
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--what", choices=["actor", "learner"], required=True)
    options = parser.parse_args()
    work = tempfile.mkdtemp(prefix="ponder-crash-trials-")
    good = sum(trial(os.path.abspath(options.ponder), options.what, seed, work)
               for seed in range(1, options.trials + 1))
    print(f"{options.what}: {good}/{options.trials} trials kept every rule "
          f"(runs in {work})")
    if good == options.trials:
        shutil.rmtree(work)
    return 0 if good == options.trials else 1


if __name__ == "__main__":
    sys.exit(main())
