#!/usr/bin/env python3
"""The scaling figure of docs/benchmarks.md: time per instant against landmark count.

    scaling_figure.py OUT.png AFTER.csv [BEFORE.csv]

reads the CSVs of bench/scaling.sh (landmarks,objects,part,reps,median_ms,p90_ms,min_ms)
and draws, on log-log axes, one line per part (the S3 planners, the S3 estimator, the
S1 and S2 coordinators): the medians of AFTER solid, of BEFORE dashed. A case that did not
finish (reps 0) is drawn at its timeout with an upward triangle: it took at least that.
The issue's goals for each part are crosses. Needs Debian's python3-matplotlib; the file
is written under a temporary name and renamed.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PARTS = {
    "s3_planners": ("both S3 planners", "tab:green"),
    "s3_estimator": ("S3 estimator", "tab:purple"),
    "s1_coordinator": ("S1 coordinator", "tab:blue"),
    "s2_coordinator": ("S2 coordinator", "tab:orange"),
}
# Issue 15's table: (landmarks, ms) per part; S1/S2 share the coordinator's goal.
GOALS = {
    "s3_planners": [(4, 0.1), (256, 5.0), (1000, 20.0)],
    "s3_estimator": [(4, 0.02), (256, 1.0), (1000, 5.0)],
    "s1_coordinator": [(4, 0.3), (256, 15.0), (1000, 60.0)],
    "s2_coordinator": [(4, 0.3), (256, 15.0), (1000, 60.0)],
}


def read(path):
    rows = {}
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            rows.setdefault(row["part"], []).append(
                (int(row["landmarks"]), float(row["median_ms"]), int(row["reps"]) > 0))
    return rows


def draw(axes, rows, style, label_suffix):
    for part, points in rows.items():
        name, colour = PARTS.get(part, (part, "black"))
        points.sort()
        axes.plot([p[0] for p in points], [p[1] for p in points], style, color=colour,
                  label=name + label_suffix)
        cut = [p for p in points if not p[2]]
        axes.plot([p[0] for p in cut], [p[1] for p in cut], "^", color=colour, markersize=8)


def main(argv):
    if len(argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    out, after = argv[1], read(argv[2])
    figure, axes = plt.subplots(figsize=(7.5, 5))
    draw(axes, after, "o-", "")
    if len(argv) == 4:
        draw(axes, read(argv[3]), "s--", " (before)")
    for part, goals in GOALS.items():
        if part in after:
            axes.plot([g[0] for g in goals], [g[1] for g in goals], "x",
                      color=PARTS[part][1], markersize=9)
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("landmarks (objects: 1, 2, 4, 16, 32)")
    axes.set_ylabel("time per instant [ms], median, one core")
    axes.set_title("Science core per instant (x: issue 15's goals, ^: cut off, took longer)")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    temporary = out + ".tmp.png"
    figure.savefig(temporary, dpi=110)
    os.replace(temporary, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
