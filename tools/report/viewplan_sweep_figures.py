#!/usr/bin/env python3
"""Figures of a `viewplan sweep` folder: each error against the swept value.

    viewplan_sweep_figures.py DIR

reads DIR/summary.json (cli/sweep.hpp) and writes DIR/figures/:

    sweep_robot_head_error.png   robot head error (log y) against the first swept key
    sweep_object_error.png       object error (log y) against the first swept key

One line per strategy, with its 95 % band (mean ± the interval over seeds); with more than
one swept key, one line per strategy and combination of the other keys' values. The values
are placed evenly in the order given (a sweep often starts at 0, which a log x axis cannot
show). Each reference (--also) is a dashed horizontal line per strategy. Needs Debian's
python3-matplotlib. Each file is written under a temporary name and renamed.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"S1": "tab:blue", "S2": "tab:orange", "S3": "tab:green"}
STYLES = ["-", "--", ":", "-."]
ERRORS = {"robot_head_error": "robot head error [m]", "object_error": "object error [m]"}


def series(summary, error):
    """{(strategy, other values): [(x index, mean, ci95)]} over the points."""
    axes = summary["axes"]
    first = axes[0]["key"]
    x_of = {value: i for i, value in enumerate(axes[0]["values"])}
    lines = {}
    for point in summary["points"]:
        others = tuple(f"{a['key']}={point['values'][a['key']]}" for a in axes[1:])
        for strategy, errors in point["strategies"].items():
            statistic = errors[error]
            lines.setdefault((strategy, others), []).append(
                (x_of[point["values"][first]], statistic["mean"], statistic["ci95"] or 0.0))
    return lines


def figure(summary, error, path):
    axes = summary["axes"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    others_seen = sorted({others for (_, others) in series(summary, error)})
    for (strategy, others), points in sorted(series(summary, error).items()):
        points.sort()
        x = [p[0] for p in points]
        mean = [p[1] for p in points]
        low = [max(p[1] - p[2], 1e-12) for p in points]
        high = [p[1] + p[2] for p in points]
        style = STYLES[others_seen.index(others) % len(STYLES)]
        label = strategy + (f" ({', '.join(others)})" if others else "")
        colour = COLOURS.get(strategy)
        ax.plot(x, mean, style, marker="o", color=colour, label=label)
        ax.fill_between(x, low, high, color=colour, alpha=0.15)
    for reference in summary["references"]:
        for strategy, errors in sorted(reference["strategies"].items()):
            ax.axhline(errors[error]["mean"], color=COLOURS.get(strategy), linestyle="--",
                       linewidth=1, alpha=0.8)
            ax.annotate(f"{strategy} {reference['label']}", (len(axes[0]["values"]) - 1,
                        errors[error]["mean"]), fontsize=7, color=COLOURS.get(strategy),
                        ha="right", va="bottom")
    ax.set_xticks(range(len(axes[0]["values"])))
    ax.set_xticklabels(axes[0]["values"])
    ax.set_xlabel(axes[0]["key"])
    ax.set_yscale("log")
    ax.set_ylabel(ERRORS[error])
    runs = summary["seeds"]
    ax.set_title(f"{ERRORS[error]} against {axes[0]['key']} ({runs} seeds, 95 % bands)",
                 fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    temporary = path + ".tmp.png"
    fig.savefig(temporary, dpi=120)
    plt.close(fig)
    os.replace(temporary, path)


def main(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as file:
        summary = json.load(file)
    figures = os.path.join(out_dir, "figures")
    os.makedirs(figures, exist_ok=True)
    for error in ERRORS:
        figure(summary, error, os.path.join(figures, f"sweep_{error}.png"))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
