"""The file names of a Ponder sweep directory and how to read them, for the
Python scripts (docs/sweep_directory.md).

The C++ library sweepdir/ owns these names; the test
tests/sweepdir/python_names_test.cc keeps this module equal to it. `ponder
plot` writes a copy of this file beside plot_sweep.py. A run's own files are
run_files.py's.

    for row in sweep_files.read_runs(sweep_dir):    # sweep.csv, one per run
        episodes = run_files.read_episodes(sweep_files.run_dir(sweep_dir, row))

For shell scripts:

    python3 plot/sweep_files.py spec SWEEP_DIR           # prints sweep.json
    python3 plot/sweep_files.py run_dir SWEEP_DIR RUN    # e.g. RUN n32-s1
"""

SWEEP_JSON = "sweep.json"
SWEEP_CSV = "sweep.csv"
RESULTS_MD = "results.md"
RUNS = "runs"
FIGURES = "figures"
FIGURE_DATA = "figures/data"
ENTROPY_INDEX_FILE = "entropy_index.csv"  # in FIGURE_DATA
# `ponder sweep --emit=k8s`: the aggregation Job's kustomization.
AGGREGATE_MANIFESTS = "aggregate"

SWEEP_COLUMNS = [
    "planning", "n_mcts", "seed", "final_performance",
    "final_window_episodes", "episodes", "unfinished_episodes", "real_steps",
    "traces", "traces_per_step", "updates", "weights_version",
    "samples_dropped", "bad_messages", "overshoot_s", "budget_s",
    "budget_kind", "plan_s", "act_s", "learn_s", "messaging_s", "waiting_s",
    "other_s", "total_s", "dir", "seed_difference_to_best", "mean_ci_low",
    "mean_ci_high", "difference_to_best", "difference_ci_low",
    "difference_ci_high", "paired_seeds", "tied_with_best",
]


def _path(sweep_dir, name):
    import os
    return os.path.join(sweep_dir, *name.split("/"))


def read_spec(sweep_dir):
    """SWEEP_DIR/sweep.json as a dict: the grid and the shared settings."""
    import json
    with open(_path(sweep_dir, SWEEP_JSON)) as f:
        return json.load(f)


def write_spec(sweep_dir, spec):
    """Writes `spec` as SWEEP_DIR/sweep.json (e.g. the union of two sweeps'
    grids, for `ponder sweep --aggregate`), creating SWEEP_DIR."""
    import json
    import os
    os.makedirs(sweep_dir, exist_ok=True)
    with open(_path(sweep_dir, SWEEP_JSON), "w") as f:
        json.dump(spec, f, indent=2)


def read_runs(sweep_dir):
    """The rows of SWEEP_DIR/sweep.csv (its finished runs, in grid order) as
    dicts keyed by SWEEP_COLUMNS; ValueError if it has a column this module
    does not know (another Ponder version). An older file may lack some."""
    import csv
    path = _path(sweep_dir, SWEEP_CSV)
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        unknown = [c for c in reader.fieldnames or [] if c not in SWEEP_COLUMNS]
        if unknown or "dir" not in (reader.fieldnames or []):
            raise ValueError("%s: columns %s, expected %s"
                             % (path, reader.fieldnames, SWEEP_COLUMNS))
        return list(reader)


def run_dir(sweep_dir, run):
    """The run directory of `run`: a row of read_runs() or a run's name
    ("n8-s1", "paper-s1", "kl-n8-s1")."""
    if isinstance(run, dict):
        return _path(sweep_dir, run["dir"])
    return _path(sweep_dir, RUNS + "/" + run)


def figures_dir(sweep_dir):
    """Where `ponder plot` writes the sweep's figures."""
    return _path(sweep_dir, FIGURES)


def figure_data(sweep_dir, name=None):
    """The folder of the data computed for the figures, or its file `name`
    (as entropy_index.csv's `file` and `states` columns name them)."""
    return _path(sweep_dir, FIGURE_DATA if name is None
                 else FIGURE_DATA + "/" + name)


def link_runs(source_dir, target_dir):
    """Links every run folder of sweep SOURCE_DIR into sweep TARGET_DIR's
    runs/ (created), so one sweep directory aggregates the runs of several."""
    import os
    source = _path(source_dir, RUNS)
    target = _path(target_dir, RUNS)
    os.makedirs(target, exist_ok=True)
    for name in sorted(os.listdir(source)):
        os.symlink(os.path.realpath(os.path.join(source, name)),
                   os.path.join(target, name))


def main(argv):
    import json
    import sys
    if len(argv) == 3 and argv[1] == "spec":
        print(json.dumps(read_spec(argv[2])))
    elif len(argv) == 4 and argv[1] == "run_dir":
        print(run_dir(argv[2], argv[3]))
    else:
        sys.exit("usage: sweep_files.py spec SWEEP_DIR | "
                 "run_dir SWEEP_DIR RUN")


if __name__ == "__main__":
    import sys
    main(sys.argv)
