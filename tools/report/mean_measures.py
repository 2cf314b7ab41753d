#!/usr/bin/env python3
"""Mean uncertainty measures of a results folder, per strategy, beside the NEES.

    mean_measures.py DIR

reads DIR/runs/<strategy>-seed<N>.csv (the recorder's, or viewplan run's) and prints a
markdown table: v_sl (eq. 1) and v_ot (eq. 3) after each instant's update, and the foot
NEES (2 dof), each averaged over the run's instants and then over seeds (± the standard
error of that mean). docs/results.md uses it for the paper's covariance ordering.
"""
import csv
import math
import os
import re
import sys

RUN = re.compile(r"^(S[123])-seed(\d+)\.csv$")


def mean_and_error(values):
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan")
    variance = sum((v - mean) ** 2 for v in values) / (n - 1)
    return mean, math.sqrt(variance / n)


def main(out_dir):
    runs = os.path.join(out_dir, "runs")
    per_strategy = {}
    for name in sorted(os.listdir(runs)):
        match = RUN.match(name)
        if not match:
            continue
        with open(os.path.join(runs, name), newline="") as file:
            rows = list(csv.DictReader(file))
        run_means = {key: sum(float(r[key]) for r in rows) / len(rows)
                     for key in ("v_sl", "v_ot", "foot_nees")}
        per_strategy.setdefault(match.group(1), []).append(run_means)
    print("| strategy | runs | v_sl [m] | v_ot [m] | foot NEES (2 dof) |")
    print("|---|---|---|---|---|")
    for strategy, runs_of in sorted(per_strategy.items()):
        cells = []
        for key in ("v_sl", "v_ot", "foot_nees"):
            mean, error = mean_and_error([r[key] for r in runs_of])
            cells.append(f"{mean:.4f} ± {error:.4f}" if key != "foot_nees"
                         else f"{mean:.2f} ± {error:.2f}")
        print(f"| {strategy} | {len(runs_of)} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
