#!/usr/bin/env python3
"""Figures of a viewplan results folder, like the paper's Figs. 4-18.

    viewplan_figures.py DIR

reads DIR/runs/<strategy>-seed<N>.csv, -features.csv and .json (written by the recorder)
and writes DIR/figures/:

    top_view.png         true and estimated head paths, landmarks, objects (first seed)
    errors.png           robot head and object error over instants (mean over seeds)
    covariances.png      v_sl (eq. 1) and v_ot (eq. 3) over instants (mean over seeds)
    view_directions.png  pan and tilt of both cameras over instants (first seed; their
                         tasks are in duties.png)
    duties.png           who looked at what: each camera's task per instant (first seed)
    compute.png          median planning and estimation time per instant, per strategy

Needs Debian's python3-matplotlib and python3-numpy. Each file is written under a
temporary name and renamed.
"""
import csv
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"S1": "tab:blue", "S2": "tab:orange", "S3": "tab:green", "S4": "tab:red"}
RUN_NAME = re.compile(r"^(S[1234])-seed(\d+)\.csv$")


def read_csv(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


def column(rows, name):
    """A CSV column as numbers; an empty cell (no filter held the object) is NaN."""
    return np.array([float(row[name]) if row[name] != "" else np.nan for row in rows])


def load(directory):
    runs = {}
    for name in sorted(os.listdir(os.path.join(directory, "runs"))):
        match = RUN_NAME.match(name)
        if not match:
            continue
        base = os.path.join(directory, "runs", name[: -len(".csv")])
        if not os.path.exists(base + ".json"):
            continue  # not finished: the recorder writes the .json last
        strategy, seed = match.group(1), int(match.group(2))
        with open(base + ".json") as file:
            summary = json.load(file)
        runs.setdefault(strategy, []).append(
            {
                "seed": seed,
                "instants": read_csv(base + ".csv"),
                "features": read_csv(base + "-features.csv"),
                "summary": summary,
            }
        )
    for strategy in runs:
        runs[strategy].sort(key=lambda run: run["seed"])
    return runs


def save(figure, path):
    temporary = path + ".tmp.png"
    figure.savefig(temporary, dpi=110, bbox_inches="tight")
    plt.close(figure)
    os.replace(temporary, path)


def top_view(runs, path):
    strategies = sorted(runs)
    figure, axes = plt.subplots(1, len(strategies), figsize=(5.2 * len(strategies), 4.6),
                                squeeze=False)
    for axis, strategy in zip(axes[0], strategies):
        run = runs[strategy][0]
        rows = run["instants"]
        xs = np.concatenate([column(rows, "true_head_x"), column(run["features"], "true_x")])
        ys = np.concatenate([column(rows, "true_head_y"), column(run["features"], "true_y")])
        axis.plot(column(rows, "true_head_x"), column(rows, "true_head_y"), "k-", lw=1.5,
                  label="true head path")
        axis.plot(column(rows, "est_head_x"), column(rows, "est_head_y"), "--",
                  color=COLOURS.get(strategy), lw=1.5, label="estimated head path")
        features = run["features"]
        ids = sorted({row["id"] for row in features})
        for feature_id in ids:
            track = [row for row in features if row["id"] == feature_id]
            kind = track[0]["kind"]
            true_x, true_y = column(track, "true_x"), column(track, "true_y")
            est_x, est_y = column(track, "est_x"), column(track, "est_y")
            if kind == "landmark":
                axis.plot(true_x[0], true_y[0], "ks", ms=7,
                          label="landmark" if feature_id == ids[0] else None)
            else:
                axis.plot(true_x, true_y, "r-", lw=1.2)
                axis.plot(est_x, est_y, "m:", lw=1.2)
                axis.plot(true_x[-1], true_y[-1], "r^", ms=7)
        axis.plot([], [], "r-^", label="object, true (end ▲)")
        axis.plot([], [], "m:", label="object, estimated")
        axis.set_title(f"{strategy}, seed {run['seed']}")
        axis.set_xlabel("x [m]")
        axis.set_xlim(xs.min() - 0.5, xs.max() + 0.5)
        axis.set_ylim(ys.min() - 0.5, ys.max() + 0.5)
        axis.set_aspect("equal", adjustable="box")
        axis.grid(alpha=0.3)
    axes[0][0].set_ylabel("y [m]")
    axes[0][-1].legend(loc="center right", fontsize=7)
    figure.suptitle("Top view: true and estimated paths (paper Figs. 4, 6, 8)")
    save(figure, path)


def mean_over_seeds(runs_of_strategy, name):
    values = [column(run["instants"], name) for run in runs_of_strategy]
    length = min(len(v) for v in values)
    return np.nanmean([v[:length] for v in values], axis=0)


def over_instants(runs, names, titles, ylabels, suptitle, path, log=False):
    figure, axes = plt.subplots(len(names), 1, figsize=(8, 3.0 * len(names)), sharex=True,
                                squeeze=False)
    for axis, name, title, ylabel in zip(axes[:, 0], names, titles, ylabels):
        for strategy in sorted(runs):
            count = len(runs[strategy])
            seeds = f"{count} seed{'s' if count > 1 else ''}"
            first = runs[strategy][0]["instants"][0]
            if name in first:
                axis.plot(mean_over_seeds(runs[strategy], name), color=COLOURS.get(strategy),
                          label=f"{strategy} ({seeds})")
                continue
            # A column per object instead (S4's v_ot_<id>: a tracker each, no one target).
            for key in [key for key in first if key.startswith(name + "_")]:
                axis.plot(mean_over_seeds(runs[strategy], key), color=COLOURS.get(strategy),
                          linestyle=":", label=f"{strategy} {key[len(name) + 1:]} ({seeds})")
        axis.set_title(title)
        axis.set_ylabel(ylabel)
        if log:
            axis.set_yscale("log")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=8)
    axes[-1, 0].set_xlabel("measurement instant")
    figure.suptitle(suptitle)
    save(figure, path)


def cameras_of(rows):
    """The run's cameras, in the CSV's order: one <name>_pan column each."""
    return [key[:-len("_pan")] for key in rows[0] if key.endswith("_pan")]


def view_directions(runs, path):
    strategies = sorted(runs)
    figure, axes = plt.subplots(2, len(strategies), figsize=(5.2 * len(strategies), 5.5),
                                squeeze=False, sharex=True, sharey="row")
    for index, strategy in enumerate(strategies):
        rows = runs[strategy][0]["instants"]
        for row, angle in enumerate(["pan", "tilt"]):
            axis = axes[row][index]
            for camera in cameras_of(rows):
                axis.plot(np.degrees(column(rows, f"{camera}_{angle}")), ".-", ms=3,
                          label=camera)
            axis.set_ylabel(f"{angle} [deg]")
            axis.grid(alpha=0.3)
            if row == 0:
                axis.set_title(f"{strategy}, seed {runs[strategy][0]['seed']}")
            else:
                axis.set_xlabel("measurement instant")
    axes[0][-1].legend(fontsize=8)
    figure.suptitle("Planned view directions (paper Figs. 5, 7, 9, 16-18)")
    save(figure, path)


def duties(runs, path):
    """Each camera's task per instant (the run CSV's <camera>_task columns), first seed."""
    strategies = sorted(runs)
    cameras = cameras_of(runs[strategies[0]][0]["instants"])
    names = sorted({row[f"{camera}_task"] for strategy in strategies
                    for row in runs[strategy][0]["instants"] for camera in cameras},
                   key=lambda name: (name != "sl", name))
    # Localization grey whether or not a camera served it; each object its own colour.
    objects = [name for name in names if name != "sl"]
    colour = {"sl": "0.7"} | {name: plt.cm.tab10(i % 10) for i, name in enumerate(objects)}
    height = 0.45 * len(cameras)
    figure, axes = plt.subplots(len(strategies), 1,
                                figsize=(9, 1.3 + height * len(strategies)),
                                squeeze=False, sharex=True)
    for index, strategy in enumerate(strategies):
        axis = axes[index][0]
        rows = runs[strategy][0]["instants"]
        for level, camera in enumerate(reversed(cameras)):
            for name in names:
                spans = [(int(row["instant"]) - 0.5, 1.0) for row in rows
                         if row[f"{camera}_task"] == name]
                axis.broken_barh(spans, (level - 0.4, 0.8), color=colour[name])
        axis.set_yticks(range(len(cameras)), list(reversed(cameras)))
        axis.set_title(f"{strategy}, seed {runs[strategy][0]['seed']}", fontsize=9)
    axes[-1][0].set_xlabel("measurement instant")
    handles = [matplotlib.patches.Patch(color=colour[name], label=name) for name in names]
    axes[-1][0].legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.6),
                       fontsize=8, ncol=min(len(names), 8))
    figure.suptitle("Who looked at what: each camera's task per instant (sl, ot:<object>)")
    save(figure, path)


def compute(runs, path):
    strategies = sorted(runs)
    stages = ["planning", "estimation", "measurement"]
    figure, axis = plt.subplots(figsize=(7, 3.8))
    width = 0.8 / len(stages)
    for offset, stage in enumerate(stages):
        medians = [1e3 * np.median([run["summary"]["compute"][stage]["median_s"]
                                    for run in runs[strategy]]) for strategy in strategies]
        axis.bar(np.arange(len(strategies)) + offset * width, medians, width, label=stage)
    axis.set_xticks(np.arange(len(strategies)) + width, strategies)
    axis.set_ylabel("median per instant [ms]")
    axis.set_title("Compute per instant and stage (median over instants, then seeds)")
    axis.grid(alpha=0.3, axis="y")
    axis.legend(fontsize=8)
    save(figure, path)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    directory = argv[1]
    runs = load(directory)
    if not runs:
        print(f"viewplan_figures: no finished run in {directory}/runs", file=sys.stderr)
        return 1
    out = os.path.join(directory, "figures")
    os.makedirs(out, exist_ok=True)
    top_view(runs, os.path.join(out, "top_view.png"))
    over_instants(runs, ["head_error", "object_error"],
                  ["robot head error", "object error (mean over objects)"], ["[m]", "[m]"],
                  "Absolute errors over instants (paper Figs. 10, 11)",
                  os.path.join(out, "errors.png"))
    over_instants(runs, ["v_sl", "v_ot"],
                  ["v_sl: robot position uncertainty (eq. 1)",
                   "v_ot: tracked object's uncertainty (eq. 3)"], ["[m]", "[m]"],
                  "Uncertainty measures over instants (paper Figs. 12, 13)",
                  os.path.join(out, "covariances.png"), log=True)
    view_directions(runs, os.path.join(out, "view_directions.png"))
    duties(runs, os.path.join(out, "duties.png"))
    compute(runs, os.path.join(out, "compute.png"))
    print(f"viewplan_figures: 6 figures in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
