"""Success per problem and variant of a `graspkit compare` results folder (`scripts/plot success`).

Reads summary.json and the wide CSVs planned.csv, reachable.csv and feasible.csv (1 or 0 per
problem and variant, empty where there is no value: reachable without a hand), plus
sim_hold_rate.csv when the comparison simulated. Draws one panel per outcome, problems on the x
axis, one bar per variant; a cell without a value is a grey cross at the foot of its bar's place,
and a zero an outlined stub, so "not reachable" (a stub) and "nothing to reach" (a cross) stay
apart.
"""

import math
import os

import compare_plots
from compare_plots import COLORS, CompareError, load_summary, load_wide

OUTCOMES = [("planned.csv", "planned"),
            ("reachable.csv", "reachable (palm found)"),
            ("feasible.csv", "feasible")]


def success_figure(plt, summary, panels):
    """panels: [(label, array [problem, variant])]; returns (fig, one-line info)."""
    problems, variants = summary["_problems"], summary["_variants"]
    width = 0.8 / len(variants)
    fig, axes = plt.subplots(len(panels), 1, sharex=True,
                             figsize=(max(6.0, 1.2 * len(problems) + 2.5), 1.9 * len(panels) + 1.0))
    if len(panels) == 1:
        axes = [axes]
    counts = []
    for ax, (label, values) in zip(axes, panels):
        crossed = False
        for k, v in enumerate(variants):
            xs = [p + (k - (len(variants) - 1) / 2) * width for p in range(len(problems))]
            ys = values[:, k]
            color = COLORS[k % len(COLORS)]
            ax.bar(xs, [0.0 if math.isnan(y) else y for y in ys], width * 0.9, color=color,
                   label=v if ax is axes[0] else None)
            # A zero as an outlined stub, so "no" is visible and differs from "no value".
            zeros = [x for x, y in zip(xs, ys) if y == 0.0]
            if zeros:
                ax.bar(zeros, [0.03] * len(zeros), width * 0.9, facecolor="white",
                       edgecolor=color, linewidth=1.0)
            missing = [x for x, y in zip(xs, ys) if math.isnan(y)]
            if missing:
                ax.plot(missing, [0.05] * len(missing), "x", color="0.5", markersize=5,
                        label="no value" if not crossed else None)
                crossed = True
            have = [y for y in ys if not math.isnan(y)]
            counts.append(f"{label} {v} {sum(have):g}/{len(have)}")
        ax.set_ylim(0, 1.08)
        ax.set_yticks([0, 0.5, 1])
        ax.set_ylabel(label, fontsize=8)
        ax.grid(axis="y", alpha=0.3)
        if crossed:
            ax.legend(loc="upper right", fontsize=7)
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=7, title="variant",
                   title_fontsize=7)
    axes[-1].set_xticks(range(len(problems)))
    axes[-1].set_xticklabels(problems, rotation=20, ha="right", fontsize=8)
    axes[0].set_title("success per problem and variant (bar: yes, outlined stub: no, x: no value)", fontsize=9)
    fig.tight_layout()
    return fig, "; ".join(counts)


def run(folder, save, output=None, out=None):
    """Writes success_per_problem (.png, or output's extension) for results folder `folder`;
    returns the path written. A missing planned/reachable/feasible CSV is an error (a folder
    written before these files existed); a missing sim_hold_rate.csv leaves its panel out."""
    import sys
    out = out or sys.stdout
    if not os.path.isdir(folder):
        raise CompareError(f"{folder}: no such folder")
    summary = load_summary(folder)
    panels = []
    for name, label in OUTCOMES:
        path = os.path.join(folder, name)
        try:
            panels.append((label, load_wide(path, summary)))
        except compare_plots.Missing:
            raise CompareError(f"{path}: no such file (graspkit compare writes it since issue 19; "
                               f"re-run the comparison)")
    try:
        panels.append(("held (sim rate)",
                       load_wide(os.path.join(folder, "sim_hold_rate.csv"), summary)))
    except compare_plots.Missing:
        pass
    target = output or os.path.join(folder, "plots", "success_per_problem.png")
    os.makedirs(os.path.dirname(os.path.abspath(target)), exist_ok=True)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, info = success_figure(plt, summary, panels)
    try:
        save(fig, target)
    finally:
        plt.close(fig)
    print(f"wrote {target}: {info}", file=out)
    return target
