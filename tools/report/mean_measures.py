#!/usr/bin/env python3
"""Mean uncertainty measures of a results folder, per strategy, beside the NEES.

    mean_measures.py DIR

reads DIR/runs/<strategy>-seed<N>.csv (the recorder's, or viewplan run's) and prints a
markdown table: v_sl (eq. 1) and v_ot (eq. 3) after each instant's update, and the foot
NEES (2 dof), each averaged over the run's instants and then over seeds (± the standard
error of that mean). docs/results.md uses it for the paper's covariance ordering.

S4 tracks every moving object, so its rows have a v_ot_<id> per object instead of the
nearest object's v_ot: its v_ot cell is "–", and a second table gives each object's.
"""
import csv
import math
import os
import re
import sys

RUN = re.compile(r"^(S[1-4])-seed(\d+)\.csv$")
PER_OBJECT = re.compile(r"^v_ot_(\d+)$")


def mean_and_error(values):
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan")
    variance = sum((v - mean) ** 2 for v in values) / (n - 1)
    return mean, math.sqrt(variance / n)


def run_means(rows):
    """Each measure the run has, averaged over its instants."""
    return {key: sum(float(r[key]) for r in rows) / len(rows)
            for key in rows[0] if key in ("v_sl", "v_ot", "foot_nees") or PER_OBJECT.match(key)}


def cell(values, digits):
    values = [v for v in values if v is not None]
    if not values:
        return "–"
    mean, error = mean_and_error(values)
    return f"{mean:.{digits}f} ± {error:.{digits}f}"


def main(out_dir):
    runs = os.path.join(out_dir, "runs")
    per_strategy = {}
    for name in sorted(os.listdir(runs)):
        match = RUN.match(name)
        if not match:
            continue
        with open(os.path.join(runs, name), newline="") as file:
            rows = list(csv.DictReader(file))
        if rows:
            per_strategy.setdefault(match.group(1), []).append(run_means(rows))
    print("| strategy | runs | v_sl [m] | v_ot [m] | foot NEES (2 dof) |")
    print("|---|---|---|---|---|")
    for strategy, runs_of in sorted(per_strategy.items()):
        cells = [cell([r.get(key) for r in runs_of], 2 if key == "foot_nees" else 4)
                 for key in ("v_sl", "v_ot", "foot_nees")]
        print(f"| {strategy} | {len(runs_of)} | " + " | ".join(cells) + " |")
    objects = sorted({key for runs_of in per_strategy.values() for r in runs_of for key in r
                      if PER_OBJECT.match(key)}, key=lambda k: int(PER_OBJECT.match(k).group(1)))
    if objects:
        print()
        print("| strategy | " + " | ".join(f"v_ot of object {PER_OBJECT.match(k).group(1)} [m]"
                                         for k in objects) + " |")
        print("|---|" + "---|" * len(objects))
        for strategy, runs_of in sorted(per_strategy.items()):
            if any(k in r for r in runs_of for k in objects):
                cells = [cell([r.get(k) for r in runs_of], 4) for k in objects]
                print(f"| {strategy} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
