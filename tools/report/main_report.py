#!/usr/bin/env python3
"""The main job's report: the finding in two sentences, then the tables.

    main_report.py RESULTS_DIR

reads RESULTS_DIR/paper_dynamic-compare/summary.json, paper_static-compare/summary.json,
paper_multi_object-compare/summary.json and paper_dynamic-sweep/summary.json
(scripts/run-main.sh makes them) and writes
RESULTS_DIR/report.md. The two sentences are made from these numbers, so they say what
this run found, whatever it found.
"""
import json
import os
import sys

PAPER = {  # the paper's mean absolute errors [m], robot / object (§4.2)
    "paper_dynamic": {"S1": (0.3119, 0.1295), "S2": (0.6841, 0.2300), "S3": (0.0623, 0.0976)},
    "paper_static": {"S1": (0.0384, 0.0229), "S2": (0.030, 0.0250), "S3": (0.0285, 0.0214)},
}


def load(path):
    with open(path) as file:
        return json.load(file)


def head(strategies, strategy):
    return strategies[strategy]["robot_head_error"]["mean"]


def cell(statistic):
    interval = statistic["ci95"]
    return f"{statistic['mean']:.4f}" + (" (1 run)" if interval is None else f" ± {interval:.4f}")


def compare_table(summary):
    scenario = summary["scenario"]
    lines = ["| strategy | runs | robot head error [m] | object error [m] | foot NEES (2 dof) |"
             " paper: robot / object [m] |", "|---|---|---|---|---|---|"]
    for strategy, entry in sorted(summary["strategies"].items()):
        paper = PAPER.get(scenario, {}).get(strategy)
        lines.append(f"| {strategy} | {entry['runs']} | {cell(entry['robot_head_error'])} | "
                     f"{cell(entry['object_error'])} | {entry['foot_nees']['mean']:.2f} | "
                     + (f"{paper[0]:.4f} / {paper[1]:.4f} |" if paper else "|"))
    return "\n".join(lines)


def object_cell(entry, runs):
    """One object's error over the runs whose filter measured it, and how often it was."""
    if entry["error"] is None:
        return f"never measured (0 of {runs} runs)"
    return (f"{cell(entry['error'])}, measured {100 * entry['measured_fraction']['mean']:.0f} %"
            + ("" if entry["runs_measured"] == runs else
               f" ({entry['runs_measured']} of {runs} runs)"))


def objects_table(summary):
    """Every strategy's robot error and each object's error (summary.json's `objects`)."""
    strategies = summary["strategies"]
    objects = sorted({int(o) for entry in strategies.values() for o in entry["objects"]})
    lines = ["| strategy | runs | robot head error [m] | "
             + " | ".join(f"object {o} error [m]" for o in objects) + " |",
             "|---|---|---|" + "---|" * len(objects)]
    for strategy, entry in sorted(strategies.items()):
        cells = [object_cell(entry["objects"][str(o)], entry["runs"])
                 if str(o) in entry["objects"] else "–" for o in objects]
        lines.append(f"| {strategy} | {entry['runs']} | {cell(entry['robot_head_error'])} | "
                     + " | ".join(cells) + " |")
    return "\n".join(lines)


def sweep_table(sweep):
    key = sweep["axes"][0]["key"]
    strategies = sweep["strategies"]
    lines = [f"| {key} | " + " | ".join(f"{s} head [m]" for s in strategies) + " | "
             + " | ".join(f"{s} object [m]" for s in strategies) + " |",
             "|---|" + "---|" * (2 * len(strategies))]
    rows = [(p["values"][key], p["strategies"]) for p in sweep["points"]]
    rows += [(r["label"], r["strategies"]) for r in sweep["references"]]
    for label, entry in rows:
        lines.append(f"| {label} | "
                     + " | ".join(cell(entry[s]["robot_head_error"]) for s in strategies) + " | "
                     + " | ".join(cell(entry[s]["object_error"]) for s in strategies) + " |")
    return "\n".join(lines)


def finding(sweep):
    """Two sentences: S3 against S1/S2 where the coupled model is wrong and where it is right."""
    key = sweep["axes"][0]["key"]
    points = {p["values"][key]: p["strategies"] for p in sweep["points"]}
    wrong = points[sweep["axes"][0]["values"][0]]  # the first value: the paper's filter, 0
    s3_heads = [head(p, "S3") for p in points.values()]
    first = (f"With the paper's filter ({key} = {sweep['axes'][0]['values'][0]}: the moving "
             f"object taken as static) S3's robot head error is "
             f"{head(wrong, 'S1') / head(wrong, 'S3'):.1f}x lower than S1's and "
             f"{head(wrong, 'S2') / head(wrong, 'S3'):.1f}x lower than S2's, and S3's own "
             f"localization does not depend on the object model at all "
             f"({min(s3_heads):.4f}-{max(s3_heads):.4f} m over the sweep).")
    right = []
    for value, entry in points.items():
        if value != sweep["axes"][0]["values"][0]:
            right.append(f"{key} = {value}: S1/S3 {head(entry, 'S1') / head(entry, 'S3'):.2f}, "
                         f"S2/S3 {head(entry, 'S2') / head(entry, 'S3'):.2f}")
    for reference in sweep["references"]:
        entry = reference["strategies"]
        right.append(f"{reference['label']}: S1/S3 {head(entry, 'S1') / head(entry, 'S3'):.2f}, "
                     f"S2/S3 {head(entry, 'S2') / head(entry, 'S3'):.2f}")
    second = ("With object models that allow the object's motion, the robot head error "
              "ratios (above 1 where S3 is better) are: " + "; ".join(right) + ".")
    return first + " " + second


def main(results):
    dynamic = load(os.path.join(results, "paper_dynamic-compare", "summary.json"))
    static = load(os.path.join(results, "paper_static-compare", "summary.json"))
    multi = load(os.path.join(results, "paper_multi_object-compare", "summary.json"))
    sweep = load(os.path.join(results, "paper_dynamic-sweep", "summary.json"))
    text = f"""# viewplan main job

{finding(sweep)}

Errors are each run's mean over its instants, then the mean over seeds ± the 95 %
confidence interval of that mean. Every run is its own processes over DDS. Our walking
error is Gaussian step noise, the paper's came from a real robot, so absolute errors are
about 3x smaller than the paper's; the orderings and gaps are what compare (docs/results.md).

## The paper's dynamic scenario (`paper_dynamic-compare/`)

{compare_table(dynamic)}

## The paper's static scenario (`paper_static-compare/`)

{compare_table(static)}

## Two moving people, every strategy (`paper_multi_object-compare/`)

The paper's dynamic world with a second moving person. S1-S3 track the nearest one; S4
(DESIGN.md §7) assigns each camera a task from every task's bid, so it can track both. An
object's error is over the runs whose filter measured it (the fraction: of their instants).

{objects_table(multi)}

## Robustness to the filters' object model (`paper_dynamic-sweep/`)

S1, S2 and S3 in the paper's dynamic world, the filters' random walk swept; the references
are other object models in the same world. Figure: `paper_dynamic-sweep/figures/sweep_robot_head_error.png`
(and `sweep_object_error.png`).

{sweep_table(sweep)}
"""
    path = os.path.join(results, "report.md")
    with open(path + ".tmp", "w") as file:
        file.write(text)
    os.replace(path + ".tmp", path)
    print(f"report: {path}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
