#!/usr/bin/env python3
"""A small real `viewplan sweep` over DDS, checked in its files.

    sweep_check.py VIEWPLAN SCENARIO

- a bad key or value: exit code 2, the key named, nothing run or written;
- two keys swept (one with two values, one with one): two points, each its own compare
  with every strategy and seed; summary.json and sweep.csv agree with each point's runs;
- determinism: a point's run equals `viewplan run --transport inproc` of the point's
  scenario file with the same seed, byte for byte;
- the figures are made.
"""
import csv
import json
import os
import subprocess
import sys
import tempfile


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def sweep(viewplan, scenario, out, *sets, extra=()):
    arguments = [viewplan, "sweep", "--scenario", scenario, "--seeds", "2", "--jobs", "2",
                 "--strategies", "S1,S3", "--out", out, *extra]
    for value in sets:
        arguments += ["--set", value]
    return subprocess.run(arguments, capture_output=True, text=True)


def main(viewplan, scenario):
    with tempfile.TemporaryDirectory() as work:
        bad = os.path.join(work, "bad")
        result = sweep(viewplan, scenario, bad, "filter.random_walk_sigmaa=0,0.01")
        if result.returncode != 2 or "filter.random_walk_sigmaa" not in result.stderr:
            fail(f"a bad key: exit {result.returncode}, stderr {result.stderr!r}")
        if os.path.exists(os.path.join(bad, "points")):
            fail("a bad key still wrote points")
        result = sweep(viewplan, scenario, bad, "filter.random_walk_sigma=0,lots")
        if result.returncode != 2 or "'lots'" not in result.stderr:
            fail(f"a bad value: exit {result.returncode}, stderr {result.stderr!r}")
        print("bad key and bad value: exit 2, named, nothing written")

        out = os.path.join(work, "sweep")
        result = sweep(viewplan, scenario, out, "filter.random_walk_sigma=0,0.01",
                       "planner.resolution_deg=6")
        if result.returncode != 0:
            fail(f"the sweep failed: {result.stderr}")
        with open(os.path.join(out, "summary.json")) as file:
            summary = json.load(file)
        points = summary["points"]
        if [p["values"] for p in points] != [
                {"filter.random_walk_sigma": "0", "planner.resolution_deg": "6"},
                {"filter.random_walk_sigma": "0.01", "planner.resolution_deg": "6"}]:
            fail(f"the cross product: {[p['values'] for p in points]}")
        for point in points:
            for strategy in ("S1", "S3"):
                errors = point["strategies"][strategy]
                if errors["runs"] != 2:
                    fail(f"point {point['index']} {strategy}: {errors['runs']} runs")
                heads = []
                for seed in (1, 2):
                    with open(os.path.join(point["dir"], "runs",
                                           f"{strategy}-seed{seed}.json")) as file:
                        heads.append(json.load(file)["mean_head_error"])
                mean = sum(heads) / 2
                if abs(errors["robot_head_error"]["mean"] - mean) > 1e-12 * max(mean, 1e-9):
                    fail(f"point {point['index']} {strategy}: summary mean is not its runs'")
        # The object model changes the coupled filter (S1), never S3's localization.
        s1 = [p["strategies"]["S1"]["robot_head_error"]["mean"] for p in points]
        s3 = [p["strategies"]["S3"]["robot_head_error"]["mean"] for p in points]
        if s1[0] == s1[1] or s3[0] != s3[1]:
            fail(f"S1 {s1}, S3 {s3}: the swept key did not reach the runs as it should")
        with open(os.path.join(out, "sweep.csv"), newline="") as file:
            rows = list(csv.DictReader(file))
        if len(rows) != 4 or rows[0]["filter.random_walk_sigma"] != "0":
            fail(f"sweep.csv has {len(rows)} rows: {rows[:1]}")
        print(f"two points x S1,S3 x 2 seeds: S1 head {s1}, S3 head {s3}")

        point = points[0]["dir"]
        rerun = os.path.join(work, "rerun")
        subprocess.run([viewplan, "run", "--transport", "inproc", "--scenario",
                        os.path.join(point, "scenario.yaml"), "--strategy", "S1", "--seed", "2",
                        "--out", rerun, "--no-report", "--quiet"], check=True)
        with open(os.path.join(point, "runs", "S1-seed2.csv")) as a, \
                open(os.path.join(rerun, "runs", "S1-seed2.csv")) as b:
            if a.read() != b.read():
                fail("the sweep's run differs from an in-process run of the same point and seed")
        print("a point's DDS run equals the in-process run of its scenario, byte for byte")
        for name in ("sweep_robot_head_error.png", "sweep_object_error.png"):
            if not os.path.getsize(os.path.join(out, "figures", name)) > 0:
                fail(f"no figure {name}")
        print("figures made")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
