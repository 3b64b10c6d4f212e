"""The learner's metrics as Prometheus sees them: a live `ponder run
--metrics_bind` learner's /metrics passes `promtool check metrics`, and a
real Prometheus server, started here on loopback, scrapes it: its query API
returns ponder_episodes_total with the run_id and env labels, and the value
increases. `ponder sweep --metrics_bind` passes promtool too.

    prometheus_test.py --ponder=BUILD/cli/ponder

Exits 77 (skipped) without promtool or prometheus (scripts/setup.sh
installs Debian's prometheus, which brings both).
"""

import argparse
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "testing"))
from watch_tests import MODELED, SKIP, failer  # noqa: E402

fail = failer("prometheus_test")


def get(url, timeout=5):
    with urllib.request.urlopen(url, timeout=timeout) as answer:
        return answer.read().decode()


def promtool_check(text, what):
    checked = subprocess.run(["promtool", "check", "metrics"], input=text,
                             capture_output=True, text=True, timeout=60)
    print(f"promtool check metrics ({what}): exit {checked.returncode} "
          f"{checked.stdout.strip()} {checked.stderr.strip()}")
    if checked.returncode != 0:
        fail(f"promtool rejects the {what}'s metrics:\n{text[:3000]}")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(what, probe, deadline_s):
    deadline = time.monotonic() + deadline_s
    while time.monotonic() < deadline:
        found = probe()
        if found:
            return found
        time.sleep(0.2)
    fail(f"no {what} within {deadline_s} s")


def learner_metrics_url(log_path):
    def probe():
        try:
            with open(log_path) as log:
                match = re.search(r"metrics on (http://\S+)", log.read())
        except FileNotFoundError:
            return None
        return match and match.group(1)
    return wait_for("metrics address in " + log_path, probe, 60)


def scraped_episodes(prometheus_url):
    query = urllib.parse.urlencode({"query": "ponder_episodes_total"})
    try:
        answer = json.loads(get(f"{prometheus_url}/api/v1/query?{query}"))
    except OSError:
        return None
    results = answer.get("data", {}).get("result", [])
    return results[0] if results else None


def live_learner(args, tmp):
    run = os.path.join(tmp, "run")
    # A budget far beyond what the test needs: it stops the run (SIGINT)
    # once Prometheus has seen the counter grow.
    runner = subprocess.Popen(
        [args.ponder, "run", "--metrics_bind=127.0.0.1:0", "--n_mcts=8",
         "--budget=5000s", "--seed=1", "--out=" + run] + MODELED,
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    prometheus = None
    try:
        url = learner_metrics_url(os.path.join(run, "logs", "learner.log"))
        wait_for("episode in the learner's metrics",
                 lambda: re.search(r"^ponder_episodes_total\{.*\} [1-9]",
                                   get(url), re.M), 60)
        promtool_check(get(url), "learner")
        target = re.match(r"http://([^/]+)/", url).group(1)
        config = os.path.join(tmp, "prometheus.yml")
        with open(config, "w") as f:
            f.write("global:\n  scrape_interval: 1s\n"
                    "scrape_configs:\n  - job_name: ponder\n"
                    f"    static_configs:\n      - targets: ['{target}']\n")
        port = free_port()
        prometheus_url = f"http://127.0.0.1:{port}"
        prometheus = subprocess.Popen(
            ["prometheus", "--config.file=" + config,
             "--storage.tsdb.path=" + os.path.join(tmp, "tsdb"),
             f"--web.listen-address=127.0.0.1:{port}"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        seen = []

        def increased():
            sample = scraped_episodes(prometheus_url)
            if sample is not None:
                value = float(sample["value"][1])
                if not seen or value != seen[-1]:
                    seen.append(value)
                    print(f"Prometheus: ponder_episodes_total{sample['metric']}"
                          f" = {value}")
                if "run_id" not in sample["metric"] or \
                        sample["metric"].get("env") != "cartpole":
                    fail(f"labels {sample['metric']} lack run_id or env")
            return len(seen) >= 2 and seen[-1] > seen[0]
        wait_for("increase of ponder_episodes_total in Prometheus", increased,
                 90)
    finally:
        if prometheus is not None:
            prometheus.terminate()
            prometheus.wait(timeout=30)
        runner.send_signal(signal.SIGINT)
        runner.wait(timeout=120)


def sweep_metrics(args, tmp):
    sweep = subprocess.Popen(
        [args.ponder, "sweep", "--metrics_bind=127.0.0.1:0", "--n_mcts=2",
         "--seeds=1", "--budget=200s", "--noplot",
         "--out=" + os.path.join(tmp, "sweep")] + MODELED,
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        for line in sweep.stdout:
            match = re.match(r"metrics: (http://\S+)", line)
            if match:
                text = get(match.group(1))
                if "ponder_sweep_up 1" not in text:
                    fail("the sweep's metrics say it is not up:\n" + text)
                promtool_check(text, "sweep")
                break
        else:
            fail("ponder sweep printed no metrics address")
    finally:
        sweep.send_signal(signal.SIGINT)
        sweep.communicate(timeout=120)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ponder", required=True)
    args = parser.parse_args()
    for tool in ("promtool", "prometheus"):
        if shutil.which(tool) is None:
            print(f"prometheus_test: skipped: no {tool} (scripts/setup.sh "
                  "installs Debian's prometheus)")
            sys.exit(SKIP)
    with tempfile.TemporaryDirectory() as tmp:
        live_learner(args, tmp)
        sweep_metrics(args, tmp)
    print("prometheus_test: 1 passed, 0 failed")


if __name__ == "__main__":
    main()
