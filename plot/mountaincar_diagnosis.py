"""MountainCar: why the faithful agent forgets the goal, run by run.

  /usr/bin/python3 plot/mountaincar_diagnosis.py OUT_DIR LABEL=RUN_DIR ...

Reads each RUN_DIR/episodes.csv (a Ponder run directory) and writes
OUT_DIR/mountaincar_diagnosis.png and .svg: the share of episodes that
reached the goal (a trailing window of 25 episodes) and the mean value bias
(the search's value targets minus the returns the episodes really got,
docs/run_directory.md) against time into the budget, one line per run,
coloured by LABEL. Prints per run: episodes, goal share overall and in the
last 15% of the budget, and the value bias of the last 50 episodes.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_sweep import fail, plt, save  # noqa: E402
import run_files  # noqa: E402

WINDOW = 25
FINAL_WINDOW = 0.15


def trailing_mean(values):
    out = []
    for i in range(len(values)):
        window = values[max(0, i - WINDOW + 1):i + 1]
        out.append(sum(window) / len(window))
    return out


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        fail("usage: mountaincar_diagnosis.py OUT_DIR LABEL=RUN_DIR ...")
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    figure, (goal_axes, bias_axes) = plt.subplots(2, 1, figsize=(7, 6.5),
                                                  sharex=True)
    colours = {}
    print("| run | episodes | goal reached | in the last 15% | value bias, "
          "last 50 episodes |\n|---|---|---|---|---|")
    for argument in sys.argv[2:]:
        label, run_dir = argument.split("=", 1)
        rows = run_files.read_episodes(run_dir)
        budget = float(run_files.read_summary(run_dir)["budget_s"])
        times = [float(r["time_s"]) for r in rows]
        goals = [1.0 if r["terminated"] == "1" else 0.0 for r in rows]
        bias = [float(r["value_bias"]) for r in rows]
        colour = colours.setdefault(label, "C%d" % len(colours))
        goal_axes.plot(times, trailing_mean(goals), color=colour, alpha=0.8,
                       label=label if label not in goal_axes_labels(goal_axes)
                       else None)
        bias_axes.plot(times, trailing_mean(bias), color=colour, alpha=0.8)
        last = [g for t, g in zip(times, goals)
                if t >= (1 - FINAL_WINDOW) * budget]
        print("| %s (%s) | %d | %.0f%% | %.0f%% of %d | %+.2f |" % (
            label, os.path.basename(os.path.normpath(run_dir)), len(rows),
            100 * sum(goals) / len(goals), 100 * sum(last) / max(1, len(last)),
            len(last), sum(bias[-50:]) / len(bias[-50:])))
    goal_axes.set_ylabel("goal reached (trailing %d episodes)" % WINDOW)
    goal_axes.set_ylim(-0.02, 1.02)
    goal_axes.legend(fontsize="small")
    goal_axes.grid(alpha=0.3)
    bias_axes.set_yscale("symlog", linthresh=0.1)
    bias_axes.set_ylabel("value target - realised return")
    bias_axes.set_xlabel("modeled seconds into the budget")
    bias_axes.grid(alpha=0.3)
    goal_axes.set_title("MountainCar, n_mcts 32: value targets against what "
                        "the episodes got")
    written = []
    save(figure, out_dir, "mountaincar_diagnosis", written)
    print("\nwrote " + ", ".join(written))


def goal_axes_labels(axes):
    return {line.get_label() for line in axes.get_lines()}


if __name__ == "__main__":
    main()
