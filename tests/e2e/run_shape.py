"""Checks that run directories finished correctly and share one shape.

For each run directory (docs/run_directory.md): the run finished with no bad
messages; every one of the expected actors finished episodes and has a
ledger; the weights version advanced; each process's ledger categories sum
to its total. Across the directories: the same files, the same keys in
summary.json, budget.json and config.json, the same CSV headers, the same
process names. Prints one line per run with its figures.

    run_shape.py --actors=2 runs/multihost runs/loopback
"""

import argparse
import csv
import json
import math
import os
import sys

CATEGORIES = ("plan", "act", "learn", "messaging", "waiting", "other")


def keys(value, prefix=""):
    """Every key path in a JSON value (lists contribute their first item)."""
    if isinstance(value, dict):
        out = set()
        for key, item in value.items():
            out |= {f"{prefix}{key}"} | keys(item, f"{prefix}{key}.")
        return out
    if isinstance(value, list) and value:
        return keys(value[0], f"{prefix}[].")
    return set()


def load(run, name):
    with open(os.path.join(run, name)) as f:
        return json.load(f)


def rows(run, name):
    with open(os.path.join(run, name), newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def check_run(run, actors, errors):
    """Checks one run; returns its shape for the comparison."""
    def expect(condition, message):
        if not condition:
            errors.append(f"{run}: {message}")

    summary = load(run, "summary.json")
    budget = load(run, "budget.json")
    config = load(run, "config.json")
    episode_header, episodes = rows(run, "episodes.csv")
    learner_header, passes = rows(run, "learner.csv")

    expect(summary.get("finished") is True, "summary.json: not finished")
    expect(summary.get("bad_messages") == 0,
           f"summary.json: {summary.get('bad_messages')} bad messages")
    expect(summary.get("samples_received", 0) > 0, "no samples received")
    episode_actors = {row["actor"] for row in episodes}
    expect(len(episode_actors) == actors, f"episodes.csv has episodes from "
           f"actors {sorted(episode_actors)}, expected {actors} actors")
    versions = [int(row["weights_version"]) for row in passes]
    expect(versions and versions == sorted(versions) and
           versions[-1] > versions[0],
           f"learner.csv: weights versions do not advance: {versions[:3]}..")
    expect(summary.get("weights_version", 0) > 1,
           f"summary.json: weights_version {summary.get('weights_version')}")

    processes = budget.get("processes", [])
    names = sorted(p.get("name", "") for p in processes)
    expect(len(processes) == actors + 1,
           f"budget.json: ledgers of {names}, expected the learner and "
           f"{actors} actors")
    expect("learner" in names, "budget.json: no learner ledger")
    for process in processes + [dict(budget.get("total", {}),
                                     name="total")]:
        for clock in ("wall", "cpu"):
            ledger = process.get(clock, {})
            parts = [ledger.get(c) for c in CATEGORIES]
            total = ledger.get("total")
            if None in parts or total is None:
                expect(False, f"budget.json: {process['name']} {clock} "
                       f"lacks a category or its total: {sorted(ledger)}")
                continue
            expect(math.isclose(sum(parts), total, rel_tol=1e-6,
                                abs_tol=1e-3),
                   f"budget.json: {process['name']} {clock} categories sum "
                   f"to {sum(parts)}, total {total}")
    print(f"{run}: {summary.get('episodes')} episodes from "
          f"{len(episode_actors)} actors, weights version "
          f"{summary.get('weights_version')}, {summary.get('samples_received')}"
          f" samples, final performance {summary.get('final_performance')}, "
          f"overshoot {budget.get('overshoot_s')} s, ledgers {names}")
    files = {name for name in os.listdir(run)
             if name not in ("logs", "progress.json")}
    return {"files": sorted(files), "summary.json": sorted(keys(summary)),
            "budget.json": sorted(keys(budget)),
            "config.json": sorted(keys(config.get("settings", config))),
            "episodes.csv": episode_header, "learner.csv": learner_header,
            "process names": names}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--actors", type=int, required=True)
    parser.add_argument("runs", nargs="+")
    args = parser.parse_args()
    errors = []
    shapes = {}
    for run in args.runs:
        try:
            shapes[run] = check_run(run, args.actors, errors)
        except (OSError, ValueError, KeyError, TypeError) as e:
            errors.append(f"{run}: unreadable run directory: {e}")
    if len(shapes) == len(args.runs):
        first, *others = args.runs
        for other in others:
            for part, shape in shapes[first].items():
                if shapes[other][part] != shape:
                    errors.append(f"{other} and {first} differ in {part}: "
                                  f"{shapes[other][part]} vs {shape}")
    for error in errors:
        print(f"FAIL: {error}")
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
