"""`ponder serve` in a real browser: headless Chromium (page_check.mjs)
loads the page of a finished sweep with an extra axis (one trade-off curve
per value, each with its best), of one of its runs, and of a live
`ponder run --serve`; the return chart draws one point per row of
episodes.csv, grows while the run goes on, where the time went shows
before the run ends, and no JavaScript error is thrown or logged. Also: `ponder serve` refuses a PATH that is neither a run
nor a sweep, and a path outside PATH. Screenshots land in --shots.

    browser_test.py --ponder=BUILD/cli/ponder --check=page_check.mjs --shots=DIR

Exits 77 (skipped) without Chromium or Node.js (scripts/setup.sh installs
Chromium; Node.js comes with the machine, npm with it).
"""

import argparse
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "testing"))
from watch_tests import MODELED, SKIP, failer  # noqa: E402

fail = failer("browser_test")


def page_check(args, url, *checks):
    command = ["node", args.check, "--url=" + url,
               "--chromium=" + args.chromium] + list(checks)
    result = subprocess.run(command, capture_output=True, text=True,
                            timeout=150)
    line = result.stdout.strip().splitlines()[-1] if result.stdout.strip() else ""
    print(f"page_check {url}: {line}")
    if result.returncode != 0:
        fail(f"{url}: {line or result.stderr[-2000:]}")
    return json.loads(line)


def first_url(process, prefix):
    """The address `ponder serve` or `ponder run --serve` printed."""
    for line in process.stdout:
        match = re.search(prefix + r".*?(http://\S+/)", line)
        if match:
            return match.group(1)
    fail(f"no line with the page's address (`{prefix}`) from the command")


def raw_get(url, path):
    host, port = re.match(r"http://([^:/]+):(\d+)/", url).groups()
    with socket.create_connection((host, int(port)), timeout=10) as s:
        s.sendall(f"GET {path} HTTP/1.1\r\nHost: x\r\nConnection: close"
                  "\r\n\r\n".encode())
        answer = b""
        while chunk := s.recv(65536):
            answer += chunk
    return int(answer.split(b" ")[1]), answer


def finished_sweep(args, tmp):
    sweep = os.path.join(tmp, "sweep")
    # One extra axis of two values: one curve per value, each with its own
    # best.
    subprocess.run([args.ponder, "sweep", "--grid=learning_rate=0.001,0.01",
                    "--n_mcts=2,8", "--seeds=1", "--budget=10s", "--noplot",
                    "--out=" + sweep] + MODELED,
                   check=True, stdout=subprocess.DEVNULL, timeout=300)
    serve = subprocess.Popen([args.ponder, "serve", sweep,
                              "--bind=127.0.0.1:0"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    try:
        url = first_url(serve, "serving the sweep")
        checked = page_check(
            args, url, "--expect-tradeoff=2", "--expect-curves=2",
            "--expect-points=4", "--expect-best=2", "--expect-links=4",
            "--screenshot=" + os.path.join(args.shots, "sweep_page.png"))
        print(f"sweep: {checked['counts']['curves']} curves, "
              f"{checked['counts']['tradeoff_points']} points, "
              f"{checked['counts']['best']} best marks drawn")
        # Each run's page, one click away.
        run = "runs/learning_rate=0.01_n8-s1"
        page_check(args, url + "run/" + run + "/",
                   "--episodes=" + os.path.join(sweep, run, "episodes.csv"))
        status, answer = raw_get(url, "/files/../../../../etc/passwd")
        if status != 404 or b"root:" in answer:
            fail(f"a path outside the sweep answered {status}")
    finally:
        serve.terminate()
        _, log = serve.communicate(timeout=30)
    if "refused /files/../../../../etc/passwd" not in log:
        fail("the refused path was not logged: " + log[-1000:])
    neither = subprocess.run([args.ponder, "serve", tmp], capture_output=True,
                             text=True, timeout=30)
    if neither.returncode != 2 or "neither a run directory" not in neither.stderr:
        fail(f"`ponder serve {tmp}` exited {neither.returncode}: "
             f"{neither.stderr}")


def live_run(args, tmp):
    run = os.path.join(tmp, "live")
    process = subprocess.Popen(
        [args.ponder, "run", "--serve", "--n_mcts=8", "--budget=300s",
         "--seed=1", "--out=" + run] + MODELED,
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        url = first_url(process, "page: ")
        checked = page_check(args, url + "?poll_ms=250", "--live",
                             "--episodes=" + os.path.join(run, "episodes.csv"),
                             "--screenshot=" + os.path.join(args.shots,
                                                            "run_page.png"),
                             "--timeout=120")
    finally:
        output, _ = process.communicate(timeout=300)
    if process.returncode != 0:
        fail(f"ponder run exited {process.returncode}: {output[-2000:]}")
    print(f"live run: the page drew {checked['live_counts']} points while "
          f"the run went on, {checked['rows']} at its end; the time split of "
          f"{checked['split_while_live']} processes while it went on")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ponder", required=True)
    parser.add_argument("--check", required=True)
    parser.add_argument("--shots", required=True)
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    args = parser.parse_args()
    if not os.access(args.chromium, os.X_OK):
        print(f"browser_test: skipped: no Chromium at {args.chromium} "
              "(scripts/setup.sh installs Debian's chromium)")
        sys.exit(SKIP)
    if shutil.which("node") is None:
        print("browser_test: skipped: no Node.js to drive Chromium")
        sys.exit(SKIP)
    os.makedirs(args.shots, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        finished_sweep(args, tmp)
        live_run(args, tmp)
    print("browser_test: 1 passed, 0 failed")


if __name__ == "__main__":
    main()
