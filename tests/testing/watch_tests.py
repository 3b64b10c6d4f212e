"""What the tests that watch a live run from outside share
(tests/serve/browser_test.py, tests/metrics/prometheus_test.py): the
modeled settings that make a short run the same on any machine, the exit
code that tells ctest a test skipped, and how a failure ends one.

    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "testing"))
    from watch_tests import MODELED, SKIP, failer
    fail = failer("browser_test")
"""

import sys

# ctest's SKIP_RETURN_CODE for these tests.
SKIP = 77
MODELED = ["--env=cartpole", "--budget_kind=modeled",
           "--cost_profile=paper2019", "--schedule=sync"]


def failer(test):
    """fail(message): prints `test: FAILED: message` and exits 1."""
    def fail(message):
        print(f"{test}: FAILED: {message}")
        sys.exit(1)
    return fail
