"""Figures of a Ponder sweep: `ponder plot DIR` runs this (embedded in the
binary, written to DIR's figures folder with the modules it imports) as
`/usr/bin/python3 plot_sweep.py DIR`.

Reads the sweep's table of runs and every run's episodes.csv, and for
RaceCar the entropy grids `ponder plot` computed from the runs' checkpoints,
through sweep_files.py and run_files.py. Writes PNG and SVG into the
sweep's figures folder:
  learning_curves  return vs time into the budget, mean over seeds +- s.e.
  tradeoff         final performance vs n_mcts (log2 axis), +- s.e., of
                   the fixed runs, with each adaptive planning rule as a
                   marked point at its realised mean traces per step

  time_split       stacked plan/act/learn/messaging/waiting per n_mcts

A sweep with extra axes (`ponder sweep --grid`) has one trade-off curve per
combination of their values, each with its best marked, one panel of
learning curves per combination, and one group of bars per combination.
  policy_entropy   RaceCar: policy entropy over the ball's (x, y) at
                   several checkpoints (only when the grids exist), with
                   the states visited (the replay buffer at each checkpoint)
Exits 3 if matplotlib is missing, 2 on unusable input.
"""
import csv
import math
import os
import sys

import run_files
import sweep_files

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_sweep.py: matplotlib is not installed for "
                     + sys.executable + " (Debian: apt-get install "
                     "python3-matplotlib)\n")
    sys.exit(3)

CATEGORIES = ["plan", "act", "learn", "messaging", "waiting"]
CURVE_POINTS = 80


def fail(message):
    sys.stderr.write("plot_sweep.py: " + message + "\n")
    sys.exit(2)


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        fail("cannot read %s: %s" % (path, e))


def read_runs(sweep_dir):
    """The sweep's table of finished runs (sweep_files.read_runs)."""
    try:
        return sweep_files.read_runs(sweep_dir)
    except (OSError, ValueError) as e:
        fail("cannot read the runs of %s: %s" % (sweep_dir, e))


def mean_and_error(values):
    values = [v for v in values if v is not None and not math.isnan(v)]
    if not values:
        return float("nan"), float("nan")
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, float("nan")
    variance = sum((v - mean) ** 2 for v in values) / (len(values) - 1)
    return mean, math.sqrt(variance / len(values))


def smoothed_curve(episodes, budget, grid):
    """Mean return of the episodes finished in the trailing window before
    each grid time (a tenth of the budget); NaN where none finished."""
    window = budget / 10.0
    curve = []
    for t in grid:
        inside = [r for (s, r) in episodes if t - window < s <= t]
        curve.append(sum(inside) / len(inside) if inside else float("nan"))
    return curve


def save(figure, out_dir, name, written):
    figure.tight_layout()
    for extension in ("png", "svg"):
        path = os.path.join(out_dir, name + "." + extension)
        figure.savefig(path, dpi=110)
        written.append(path)
    plt.close(figure)


def planning(row):
    return row.get("planning", "fixed")


def by_axes(sweep_dir, rows):
    """[(label, rows)] per combination of the extra axes' values in file
    order, labelled "learning_rate=0.01, ..."; [(None, rows)] without axes."""
    axes = sweep_files.axes(sweep_dir)
    if not axes:
        return [(None, rows)]
    parts = {}
    for row in rows:
        label = ", ".join("%s=%s" % (a, row[a]) for a in axes)
        parts.setdefault(label, []).append(row)
    return list(parts.items())


def by_budget(rows):
    groups = {}
    for row in rows:
        if planning(row) == "fixed":
            groups.setdefault(int(row["n_mcts"]), []).append(row)
    return dict(sorted(groups.items()))


def by_rule(rows):
    """{(rule, n_mcts or None): rows} of the adaptive rules, in file order."""
    groups = {}
    for row in rows:
        if planning(row) != "fixed":
            n = int(row["n_mcts"]) if row["n_mcts"] else None
            groups.setdefault((planning(row), n), []).append(row)
    return groups


def finals_of(rows):
    return [float(r["final_performance"]) for r in rows
            if r["final_performance"] != ""]


def learning_curve_panel(axes, sweep_dir, groups, budget, grid):
    cmap = plt.get_cmap("viridis")
    for i, (n_mcts, rows) in enumerate(groups.items()):
        curves = []
        for row in rows:
            episodes = run_files.read_episodes(
                sweep_files.run_dir(sweep_dir, row))
            points = [(float(e["time_s"]), float(e["return"]))
                      for e in episodes]
            curves.append(smoothed_curve(points, budget, grid))
        means, errors = [], []
        for j in range(len(grid)):
            m, e = mean_and_error([c[j] for c in curves])
            means.append(m)
            errors.append(0.0 if math.isnan(e) else e)
        c = cmap(i / max(1, len(groups) - 1))
        axes.plot(grid, means, color=c, label="n_mcts = %d (%d seeds)"
                  % (n_mcts, len(rows)))
        axes.fill_between(grid, [m - e for m, e in zip(means, errors)],
                          [m + e for m, e in zip(means, errors)], color=c,
                          alpha=0.2, linewidth=0)


def learning_curves(sweep_dir, combinations, env, kind, out_dir, written):
    """One panel per combination of the extra axes (one panel if none)."""
    budget = max(float(r["budget_s"]) for _, groups in combinations
                 for g in groups.values() for r in g)
    grid = [budget * (i + 1) / CURVE_POINTS for i in range(CURVE_POINTS)]
    if len(combinations) == 1:
        figure, axes = plt.subplots(figsize=(7.5, 4.5))
        panels = [axes]
    else:
        figure, panels = plt.subplots(
            1, len(combinations), sharey=True, squeeze=False,
            figsize=(4.5 * len(combinations) + 1, 4.5))
        panels = panels[0]
    for axes, (label, groups) in zip(panels, combinations):
        learning_curve_panel(axes, sweep_dir, groups, budget, grid)
        if label is not None:
            axes.set_title(label, fontsize="small")
        axes.set_xlabel("time into the budget (s, %s clock)" % kind)
        axes.grid(alpha=0.3)
        axes.legend(fontsize="small")
    title = "%s: learning curves (mean over seeds, shaded +- s.e.)" % env
    if len(combinations) == 1:
        panels[0].set_title(title)
    else:
        figure.suptitle(title)
    panels[0].set_ylabel("episode return (mean over the last %.3g s)"
                         % (budget / 10))
    save(figure, out_dir, "learning_curves", written)


def tradeoff_curve(axes, groups, label, color, label_seeds):
    """The fixed rows of one combination: its mean +- s.e. per n_mcts, its
    seeds, its best; `label` and `color` None for a sweep without extra
    axes."""
    xs, means, errors = [], [], []
    for n_mcts, rows in groups.items():
        finals = finals_of(rows)
        m, e = mean_and_error(finals)
        xs.append(n_mcts)
        means.append(m)
        errors.append(0.0 if math.isnan(e) else e)
        axes.scatter([n_mcts] * len(finals), finals, color="grey", s=12,
                     alpha=0.6, zorder=2,
                     label="single seed" if n_mcts == xs[0] and label_seeds
                     else None)
    style = {} if color is None else {"color": color}
    axes.errorbar(xs, means, yerr=errors, marker="o", capsize=4, zorder=3,
                  label="fixed n_mcts: mean over seeds +- s.e."
                  if label is None else "fixed n_mcts, " + label, **style)
    finite = [(m, x) for m, x in zip(means, xs) if not math.isnan(m)]
    if finite:
        best_mean, best_x = max(finite)
        star = ({"color": "red"} if color is None
                else {"color": color, "edgecolors": "red"})
        axes.scatter([best_x], [best_mean], marker="*", s=220, zorder=4,
                     **star,
                     label="best: n_mcts = %d" % best_x if label is None
                     else "best of %s: n_mcts = %d" % (label, best_x))
    return xs


def tradeoff(combinations, env, budget, kind, out_dir, written):
    """`combinations`: (label, fixed groups, rule groups) per combination of
    the extra axes; one, labelled None, if the sweep has none."""
    figure, axes = plt.subplots(figsize=(6.5, 4.5))
    cmap = plt.get_cmap("tab10")
    xs = []
    for k, (label, groups, rules) in enumerate(combinations):
        color = None if label is None else cmap(k % 10)
        xs = sorted(set(xs) | set(tradeoff_curve(axes, groups, label, color,
                                                 label_seeds=k == 0)))
        rule_points(axes, rules, label, k)
    axes.set_xscale("log", base=2)
    if xs:
        axes.set_xticks(xs)
        axes.set_xticklabels([str(x) for x in xs])
    axes.set_title("%s: final performance vs planning budget (%g s %s)"
                   % (env, budget, kind))
    axes.set_xlabel("traces per real step, n_mcts (log2 scale)")
    axes.set_ylabel("final performance (mean return, last 15% of budget)")
    axes.grid(alpha=0.3)
    axes.legend(fontsize="small")
    save(figure, out_dir, "tradeoff", written)


def rule_points(axes, rules, label, combination):
    """Each adaptive rule at the traces per step it realised, one marker per
    rule and, without extra axes, one colour per rule."""
    markers = "sD^vP"
    cmap = plt.get_cmap("tab10")
    names = list(dict.fromkeys(rule for rule, _ in rules))
    labelled = set()
    for (rule, n_mcts), rows in rules.items():
        m, e = mean_and_error(finals_of(rows))
        traces, _ = mean_and_error([float(r["traces_per_step"]) for r in rows
                                    if r.get("traces_per_step", "") != ""])
        if math.isnan(m) or math.isnan(traces):
            continue
        i = names.index(rule)
        name = rule if label is None else "%s, %s" % (rule, label)
        color = cmap(1 + i % 9) if label is None else cmap(combination % 10)
        axes.errorbar([traces], [m], yerr=[0.0 if math.isnan(e) else e],
                      marker=markers[i % len(markers)], markersize=8,
                      linestyle="none", capsize=4, color=color,
                      zorder=5, label=None if rule in labelled else name)
        labelled.add(rule)


def time_split(combinations, env, kind, out_dir, written):
    """Bars per n_mcts, grouped by combination of the extra axes."""
    figure, axes = plt.subplots(figsize=(7, 4.5))
    labels, columns = [], []
    for label, groups in combinations:
        for n, rows in groups.items():
            labels.append(str(n) if label is None else "%s\n%s" % (n, label))
            columns.append(rows)
    bottoms = [0.0] * len(columns)
    cmap = plt.get_cmap("tab10")
    for k, category in enumerate(CATEGORIES):
        heights = []
        for rows in columns:
            heights.append(sum(float(r[category + "_s"]) for r in rows)
                           / len(rows))
        axes.bar(labels, heights, bottom=bottoms, color=cmap(k),
                 label=category)
        bottoms = [b + h for b, h in zip(bottoms, heights)]
    axes.set_title("%s: where the time went (mean per run)" % env)
    axes.set_xlabel("traces per real step, n_mcts")
    axes.set_ylabel("seconds, summed over processes (%s clock)" % kind)
    axes.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1, 1))
    save(figure, out_dir, "time_split", written)


def read_grid(path):
    rows = read_csv(path)
    xs = sorted({float(r["x"]) for r in rows})
    ys = sorted({float(r["y"]) for r in rows})
    values = [[float("nan")] * len(xs) for _ in ys]
    xi = {x: i for i, x in enumerate(xs)}
    yi = {y: i for i, y in enumerate(ys)}
    for r in rows:
        values[yi[float(r["y"])]][xi[float(r["x"])]] = float(r["entropy"])
    return xs, ys, values


def policy_entropy(sweep_dir, env, out_dir, written):
    index_path = sweep_files.figure_data(sweep_dir,
                                         sweep_files.ENTROPY_INDEX_FILE)
    if not os.path.exists(index_path):
        return
    index = read_csv(index_path)
    if not index:
        return
    budgets = sorted({int(r["n_mcts"]) for r in index})
    times = {n: sorted({float(r["time_s"]) for r in index
                        if int(r["n_mcts"]) == n}) for n in budgets}
    columns = max(len(t) for t in times.values())
    figure, grid_axes = plt.subplots(
        len(budgets), columns, figsize=(2.6 * columns + 1.6,
                                        2.5 * len(budgets) + 0.6),
        squeeze=False, constrained_layout=True)
    max_entropy = max(float(r["max_entropy"]) for r in index)
    image = None
    for row_i, n_mcts in enumerate(budgets):
        for col in range(columns):
            axes = grid_axes[row_i][col]
            if col >= len(times[n_mcts]):
                axes.axis("off")
                continue
            t = times[n_mcts][col]
            entry = [r for r in index if int(r["n_mcts"]) == n_mcts
                     and float(r["time_s"]) == t][0]
            xs, ys, values = read_grid(
                sweep_files.figure_data(sweep_dir, entry["file"]))
            image = axes.imshow(values, origin="lower", aspect="equal",
                                extent=(xs[0], xs[-1], ys[0], ys[-1]),
                                vmin=0, vmax=max_entropy, cmap="magma")
            if entry.get("states"):
                states = read_csv(
                    sweep_files.figure_data(sweep_dir, entry["states"]))
                step = max(1, len(states) // 1500)
                axes.scatter([float(r["o0"]) for r in states[::step]],
                             [float(r["o1"]) for r in states[::step]],
                             s=3, color="tab:blue", alpha=0.5, linewidths=0,
                             label="states visited (replay buffer)")
                axes.set_xlim(xs[0], xs[-1])
                axes.set_ylim(ys[0], ys[-1])
            axes.plot([0], [0], marker=">", color="cyan", markersize=7,
                      linestyle="none", label="car (facing +x)")
            axes.set_title("n_mcts=%d seed %s, t=%.0f s"
                           % (n_mcts, entry["seed"], t), fontsize="small")
            # Outer axes only: every panel shares the same extent.
            if row_i == len(budgets) - 1:
                axes.set_xlabel("ball x in car frame (m, forward)",
                                fontsize="small")
            if col == 0:
                axes.set_ylabel("ball y in car frame (m, left)",
                                fontsize="small")
            if row_i == 0 and col == 0:
                axes.legend(fontsize="x-small", loc="lower left")
    figure.suptitle("%s: policy entropy over the observation space "
                    "(t: time into the budget)" % env)
    if image is not None:
        figure.colorbar(image, ax=grid_axes, shrink=0.6,
                        label="policy entropy (nats; max ln 9 = %.2f)"
                        % max_entropy)
    for extension in ("png", "svg"):
        path = os.path.join(out_dir, "policy_entropy." + extension)
        figure.savefig(path, dpi=100)
        written.append(path)
    plt.close(figure)


def read_env(sweep_dir, row):
    try:
        summary = run_files.read_summary(sweep_files.run_dir(sweep_dir, row))
        return summary.get("env", "?").split(":")[0]
    except (OSError, ValueError):
        return "?"


def main():
    if len(sys.argv) != 2:
        fail("usage: plot_sweep.py SWEEP_DIR")
    sweep_dir = sys.argv[1]
    rows = read_runs(sweep_dir)
    if not rows:
        fail("%s has no finished runs to plot" % sweep_dir)
    out_dir = sweep_files.figures_dir(sweep_dir)
    os.makedirs(out_dir, exist_ok=True)
    summary_env = read_env(sweep_dir, rows[0])
    kind = rows[0]["budget_kind"]
    budget = float(rows[0]["budget_s"])
    combinations = [(label, by_budget(part), by_rule(part))
                    for label, part in by_axes(sweep_dir, rows)]
    fixed = [(label, groups) for label, groups, _ in combinations if groups]
    written = []
    if fixed:
        learning_curves(sweep_dir, fixed, summary_env, kind, out_dir,
                        written)
    tradeoff(combinations, summary_env, budget, kind, out_dir, written)
    if fixed:
        time_split(fixed, summary_env, kind, out_dir, written)
    policy_entropy(sweep_dir, summary_env, out_dir, written)
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
