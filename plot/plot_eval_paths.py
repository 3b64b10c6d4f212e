"""RaceCar: the paths `ponder eval` drove. `ponder eval` runs this (embedded
in the binary) as

  /usr/bin/python3 -c SCRIPT EVAL_CSV EVAL_STEPS_CSV FIGURE

Reads eval.csv (one row per episode: the settings, seed and return) and
eval_steps.csv (the car's pose and the ball after the reset and after every
step) and writes FIGURE.png and FIGURE.svg: each episode's path in the world
frame from the car's start, coloured by the episode's return, its ball as a
circle of the same colour joined by a dotted line to where the path ended. Exits 3 if matplotlib is missing, 2 on unusable
input.
"""
import csv
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_eval_paths.py: matplotlib is not installed for "
                     + sys.executable + " (Debian: apt-get install "
                     "python3-matplotlib)\n")
    sys.exit(3)


def fail(message):
    sys.stderr.write("plot_eval_paths.py: " + message + "\n")
    sys.exit(2)


def read_csv(path, needed):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = [c for c in needed if c not in (reader.fieldnames or [])]
            if missing:
                fail("%s has no column %s" % (path, ", ".join(missing)))
            return list(reader)
    except OSError as e:
        fail("cannot read %s: %s" % (path, e))


def main():
    if len(sys.argv) != 4:
        fail("usage: plot_eval_paths.py EVAL_CSV EVAL_STEPS_CSV FIGURE")
    episodes = read_csv(sys.argv[1], ["episode", "return", "checkpoint",
                                      "env", "n_mcts"])
    steps = read_csv(sys.argv[2], ["episode", "t", "x", "y", "ball_x",
                                   "ball_y"])
    if not episodes:
        fail("%s has no episodes" % sys.argv[1])
    paths = {}
    for row in steps:
        paths.setdefault(row["episode"], []).append(row)
    returns = {row["episode"]: float(row["return"]) for row in episodes}
    low, high = min(returns.values()), max(returns.values())
    colours = plt.get_cmap("viridis")
    norm = matplotlib.colors.Normalize(vmin=low, vmax=high if high > low
                                       else low + 1)
    figure, axes = plt.subplots(figsize=(6.4, 6.0))
    for episode, rows in paths.items():
        colour = colours(norm(returns.get(episode, low)))
        xs = [float(r["x"]) for r in rows]
        ys = [float(r["y"]) for r in rows]
        axes.plot(xs, ys, color=colour, linewidth=1.2, alpha=0.85)
        axes.plot(xs[-1:], ys[-1:], marker=".", color=colour, markersize=5)
        ball = (float(rows[-1]["ball_x"]), float(rows[-1]["ball_y"]))
        # Which ball the path drove at: a dotted line from where it ended.
        axes.plot([xs[-1], ball[0]], [ys[-1], ball[1]], color=colour,
                  linestyle=":", linewidth=0.8, alpha=0.7)
        axes.plot([ball[0]], [ball[1]], marker="o", markersize=9,
                  markerfacecolor="none", markeredgecolor=colour,
                  linestyle="none")
    first = next(iter(paths.values()), None)
    if first:
        axes.plot([float(first[0]["x"])], [float(first[0]["y"])], marker=">",
                  color="black", markersize=9, linestyle="none",
                  label="car's start (facing +x)")
    axes.plot([], [], marker="o", markerfacecolor="none",
              markeredgecolor="grey", linestyle="none", label="ball")
    axes.set_aspect("equal", adjustable="datalim")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.grid(True, linewidth=0.3)
    axes.legend(fontsize="small", loc="best")
    mapping = matplotlib.cm.ScalarMappable(norm=norm, cmap=colours)
    figure.colorbar(mapping, ax=axes, shrink=0.8, label="episode return")
    settings = episodes[0]
    search = ("raw policy (argmax)" if settings["n_mcts"] == "0"
              else "n_mcts=%s" % settings["n_mcts"])
    axes.set_title("%s, %s network, %s: %d episodes"
                   % (settings["env"], settings["checkpoint"], search,
                      len(episodes)), fontsize="medium")
    figure.tight_layout()
    for extension in ("png", "svg"):
        path = sys.argv[3] + "." + extension
        figure.savefig(path, dpi=110)
        print(path)
    plt.close(figure)


if __name__ == "__main__":
    main()
