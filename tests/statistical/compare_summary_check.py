#!/usr/bin/env python3
"""Runs `viewplan compare` over DDS and checks summary.json against a claim.

    compare_summary_check.py VIEWPLAN SCENARIO SEEDS gap|no-gap

gap:    S3's robot head error at least 2x below S1's and S2's, with the 95 % intervals
        (2 x upper bound of S3 < lower bounds of S1 and S2).
no-gap: neither S1 nor S2 is 2x worse than S3 in robot head error (means).
"""
import json
import os
import subprocess
import sys
import tempfile


def main(viewplan, scenario, seeds, claim):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([viewplan, "compare", "--scenario", scenario, "--seeds", seeds,
                        "--jobs", "2", "--out", out, "--no-figures"], check=True,
                       stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "summary.json")) as file:
            summary = json.load(file)["strategies"]
    head = {s: summary[s]["robot_head_error"] for s in ("S1", "S2", "S3")}
    for strategy, value in head.items():
        print(f"{strategy}: {value['mean']:.4f} +- {value['ci95']:.4f} m "
              f"({summary[strategy]['runs']} runs)")
    if claim == "gap":
        upper_s3 = head["S3"]["mean"] + head["S3"]["ci95"]
        ok = all(2 * upper_s3 < head[s]["mean"] - head[s]["ci95"] for s in ("S1", "S2"))
    else:
        ok = all(head[s]["mean"] < 2 * head["S3"]["mean"] for s in ("S1", "S2"))
    print(f"claim '{claim}':", "holds" if ok else "FAILS")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[4] not in ("gap", "no-gap"):
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
