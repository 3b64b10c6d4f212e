"""The same sweep under several cost profiles: how the optimum moves with
the cost structure.

  /usr/bin/python3 plot/compare_profiles.py OUT_DIR LABEL=SWEEP_DIR ...

Reads each SWEEP_DIR's table of runs (a Ponder sweep, e.g. under
--budget_kind=modeled with --cost_profile=LABEL), prints a Markdown table
(final performance per n_mcts, mean +- s.e. over seeds, per profile, the
best marked) and writes OUT_DIR/profile_tradeoff.png and .svg: final
performance against n_mcts, one line per profile, each best marked.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_sweep import (by_budget, fail, mean_and_error, plt, read_runs,  # noqa: E402
                        save)


def finals_by_budget(sweep_dir):
    """{n_mcts: (mean, standard error, runs)} of the sweep's final
    performances."""
    rows = read_runs(sweep_dir)
    if not rows:
        fail("%s holds no finished run" % sweep_dir)
    table = {}
    for n_mcts, group in by_budget(rows).items():
        finals = [float(r["final_performance"]) for r in group
                  if r["final_performance"] != ""]
        table[n_mcts] = mean_and_error(finals) + (len(finals),)
    return table


def markdown(tables):
    labels = list(tables)
    budgets = sorted({n for table in tables.values() for n in table})
    best = {label: max(table, key=lambda n: table[n][0])
            for label, table in tables.items()}
    lines = ["| n_mcts | " + " | ".join(labels) + " |",
             "|---|" + "---|" * len(labels)]
    for n in budgets:
        cells = []
        for label in labels:
            if n not in tables[label]:
                cells.append("")
                continue
            mean, error, _ = tables[label][n]
            text = "%.1f +- %.1f" % (mean, 0.0 if math.isnan(error) else error)
            cells.append("**%s**" % text if best[label] == n else text)
        lines.append("| %d | %s |" % (n, " | ".join(cells)))
    return "\n".join(lines)


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        fail("usage: compare_profiles.py OUT_DIR LABEL=SWEEP_DIR ...")
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    tables = {}
    for argument in sys.argv[2:]:
        label, sweep_dir = argument.split("=", 1)
        tables[label] = finals_by_budget(sweep_dir)
    figure, axes = plt.subplots(figsize=(7, 4.5))
    for label, table in tables.items():
        xs = sorted(table)
        means = [table[n][0] for n in xs]
        errors = [0.0 if math.isnan(table[n][1]) else table[n][1] for n in xs]
        line = axes.errorbar(xs, means, yerr=errors, marker="o", capsize=3,
                             label="%s (%d seeds)" % (label, table[xs[0]][2]))
        best = max(xs, key=lambda n: table[n][0])
        axes.scatter([best], [table[best][0]], marker="*", s=240, zorder=4,
                     color=line[0].get_color(), edgecolor="black")
    axes.set_xscale("log", base=2)
    ticks = sorted({n for table in tables.values() for n in table})
    axes.set_xticks(ticks)
    axes.set_xticklabels([str(n) for n in ticks])
    axes.set_title("Final performance vs planning budget per cost profile "
                   "(star: best)")
    axes.set_xlabel("traces per real step, n_mcts (log2 scale)")
    axes.set_ylabel("final performance (mean return, last 15% of budget)")
    axes.grid(alpha=0.3)
    axes.legend(fontsize="small", title="cost profile")
    written = []
    save(figure, out_dir, "profile_tradeoff", written)
    print(markdown(tables))
    print("\nwrote " + ", ".join(written))


if __name__ == "__main__":
    main()
