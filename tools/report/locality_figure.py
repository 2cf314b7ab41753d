#!/usr/bin/env python3
"""Issue 38's figure of docs/benchmarks.md: time per instant against the map's size at fixed
density (left; flat where the cost is set by what is in reach) and against the features in
reach (right).

    locality_figure.py OUT.png LOCALITY.csv

reads bench/locality.sh's CSV (sweep,landmarks,tele_range,active,part,reps,median_ms,...)
and draws, on log-log axes, one line per part: the "map" sweep against landmarks, the
"reach" sweep against the active block's features. A case that did not finish (reps 0) is
drawn at its timeout with an upward triangle. Needs Debian's python3-matplotlib; the file
is written under a temporary name and renamed.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from scaling_figure import PARTS  # noqa: E402  (the same parts, labels and colours)

def draw(axis, rows, x_key, x_label):
    for part, (label, colour) in PARTS.items():
        points = sorted((float(r[x_key]), float(r["median_ms"]), int(r["reps"]))
                        for r in rows if r["part"] == part and r[x_key])
        if not points:
            continue
        axis.plot([p[0] for p in points], [p[1] for p in points], "o-", color=colour, label=label)
        for x, y, reps in points:
            if reps == 0:
                axis.plot(x, y, "^", color=colour, markersize=10)
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.set_xlabel(x_label)
    axis.set_ylabel("time per instant [ms]")
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(fontsize=8)


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[2], newline="") as file:
        rows = list(csv.DictReader(file))
    figure, (by_map, by_reach) = plt.subplots(1, 2, figsize=(11, 4.2))
    draw(by_map, [r for r in rows if r["sweep"] == "map"], "landmarks",
         "landmarks in the map (4 per metre of wall; cameras' ranges 4.9 and 15.4 m)")
    draw(by_reach, [r for r in rows if r["sweep"] == "reach"], "active",
         "features in the active block (floor_1000, tele range 4 to 20 m)")
    by_map.set_title("against the map's size")
    by_reach.set_title("against what is in reach")
    figure.tight_layout()
    temporary = argv[1] + ".partial.png"
    figure.savefig(temporary, dpi=110)
    os.replace(temporary, argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
