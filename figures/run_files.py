"""The file names and columns of a Ponder run directory, for the Python
scripts (docs/run_directory.md).

The C++ library rundir/ owns these names; the test
tests/rundir/python_names_test.cc keeps this module equal to it. `ponder plot`
writes a copy of this file beside plot_sweep.py.
"""

CONFIG_JSON = "config.json"
PROGRESS_JSON = "progress.json"
EPISODES_CSV = "episodes.csv"
LEARNER_CSV = "learner.csv"
BUDGET_JSON = "budget.json"
SUMMARY_JSON = "summary.json"

EPISODE_COLUMNS = [
    "time_s", "actor", "episode", "weights_version", "return", "length",
    "traces_per_step", "mean_depth", "terminated", "value_bias",
    "value_abs_error", "policy_entropy", "sigma", "nu", "exploration_c",
    "replay_terminated_share",
]

LEARNER_COLUMNS = [
    "time_s", "updates", "loss", "value_loss", "policy_loss", "buffer_size",
    "weights_version", "samples_received", "samples_dropped",
]


def read_episodes(run_dir):
    """The rows of RUN_DIR/episodes.csv as dicts keyed by EPISODE_COLUMNS;
    ValueError if its header is not those columns (another Ponder version)."""
    import csv
    import os
    path = os.path.join(run_dir, EPISODES_CSV)
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != EPISODE_COLUMNS:
            raise ValueError("%s: columns %s, expected %s"
                             % (path, reader.fieldnames, EPISODE_COLUMNS))
        return list(reader)


def read_summary(run_dir):
    """RUN_DIR/summary.json as a dict."""
    import json
    import os
    with open(os.path.join(run_dir, SUMMARY_JSON)) as f:
        return json.load(f)
