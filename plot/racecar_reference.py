"""RaceCar: the original code's recorded runs next to a Ponder sweep.

  /usr/bin/python3 plot/racecar_reference.py \
      ../shared/reference/paper_racecar_runs.csv SWEEP_DIR OUT_DIR

Prints a Markdown table (per n_mcts: final performance, mean +- s.e. over
runs, and episodes per run, for both) and writes OUT_DIR/racecar_vs_original
.png: learning curves of both against the fraction of the budget spent, so
runs of different lengths line up. The original's budget is the paper's
16,200 s (its runs went on to 20,000 s; later episodes are left out).
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_sweep import mean_and_error, plt, smoothed_curve  # noqa: E402
import run_files  # noqa: E402
import sweep_files  # noqa: E402

ORIGINAL_BUDGET_S = 16200.0
FINAL_WINDOW = 0.15
POINTS = 60


def final(points, budget):
    inside = [r for t, r in points if budget * (1 - FINAL_WINDOW) < t <= budget]
    return sum(inside) / len(inside) if inside else None


def original_runs(path):
    runs = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["n_mcts"] == "adaptive":
                continue
            t = float(row["time_s"])
            if t <= ORIGINAL_BUDGET_S:
                runs.setdefault((int(row["n_mcts"]), row["run"]), []).append(
                    (t, float(row["return"])))
    return runs, {k: ORIGINAL_BUDGET_S for k in runs}


def ponder_runs(sweep_dir):
    runs, budgets = {}, {}
    for row in sweep_files.read_runs(sweep_dir):
        key = (int(row["n_mcts"]), row["seed"])
        episodes = run_files.read_episodes(sweep_files.run_dir(sweep_dir, row))
        runs[key] = [(float(x["time_s"]), float(x["return"]))
                     for x in episodes]
        budgets[key] = float(row["budget_s"])
    return runs, budgets


def by_budget(runs, budgets):
    table = {}
    for (n, _), points in runs.items():
        table.setdefault(n, []).append((points, budgets[(n, _)]))
    return dict(sorted(table.items()))


def fmt(m, e):
    if math.isnan(m):
        return "n/a"
    return "%.1f" % m + ("" if math.isnan(e) else " +- %.1f" % e)


def main():
    reference, sweep_dir, out_dir = sys.argv[1:4]
    original = by_budget(*original_runs(reference))
    ponder = by_budget(*ponder_runs(sweep_dir))
    print("| n_mcts | original: final (last 15% of 16.2 ks) | original: "
          "episodes / run | Ponder: final (last 15%) | Ponder: episodes / "
          "run |")
    print("|---|---|---|---|---|")
    for n in sorted(set(original) | set(ponder)):
        cells = []
        for table in (original, ponder):
            runs = table.get(n, [])
            finals = [final(p, b) for p, b in runs]
            cells.append(fmt(*mean_and_error([v for v in finals if v is not None])))
            cells.append("%.0f" % (sum(len(p) for p, _ in runs) / len(runs))
                         if runs else "n/a")
        print("| %d | %s |" % (n, " | ".join(cells)))

    figure, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    cmap = plt.get_cmap("viridis")
    budgets = sorted(set(original) | set(ponder))
    first = sweep_files.read_runs(sweep_dir)[0]
    ponder_title = "Ponder (Bullet car), %g s %s" % (float(first["budget_s"]),
                                                     first["budget_kind"])
    for ax, table, title in ((axes[0], original,
                              "original (PyBullet car), 16.2 ks wall"),
                             (axes[1], ponder, ponder_title)):
        for n in budgets:
            if n not in table:
                continue
            curves = [smoothed_curve(p, b, [b * (i + 1) / POINTS
                                            for i in range(POINTS)])
                      for p, b in table[n]]
            xs = [100.0 * (i + 1) / POINTS for i in range(POINTS)]
            ms = []
            for j in range(POINTS):
                col = [c[j] for c in curves if not math.isnan(c[j])]
                ms.append(sum(col) / len(col) if col else float("nan"))
            ax.plot(xs, ms, color=cmap(budgets.index(n) /
                                       max(1, len(budgets) - 1)),
                    label="n_mcts = %d (%d runs)" % (n, len(curves)))
        ax.set_title("RaceCar: " + title)
        ax.set_xlabel("budget spent (%)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    axes[0].set_ylabel("episode return (mean over a 10% window)")
    figure.tight_layout()
    os.makedirs(out_dir, exist_ok=True)
    figure.savefig(os.path.join(out_dir, "racecar_vs_original.png"), dpi=90)


if __name__ == "__main__":
    main()
