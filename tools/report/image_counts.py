#!/usr/bin/env python3
"""What the image model's cameras found over a results folder, per strategy and camera.

    image_counts.py DIR

reads the line each image camera logs when its run stops (DIR/logs/<strategy>-seed<N>/
camera-<name>.log: "camera/tele: image model over 71 instants: 103 features in view, 31
measured, 72 missed, ...; of the missed, 40 behind a nearer tag, 12 cut by the border"),
sums it over the seeds and prints a markdown table: features in view by the geometric
model's test, the share of them measured, and why the rest were lost. docs/results.md uses it for the image model's compare. A folder without image
cameras prints nothing and exits 1.
"""
import os
import re
import sys

RUN = re.compile(r"^(S[123])-seed(\d+)$")
LINE = re.compile(
    r"camera/(\w+): image model over (\d+) instants: (\d+) features in view, (\d+) measured, "
    r"(\d+) missed, (\d+) false ids, (\d+) seen in one image only, (\d+) pairs refused, "
    r"(\d+) duplicate ids; of the missed, (\d+) behind a nearer tag, (\d+) cut by the border")
FIELDS = ["instants", "in_view", "measured", "missed", "false_ids", "one_image", "refused",
          "duplicates", "occluded", "cut"]


def main(out_dir):
    logs = os.path.join(out_dir, "logs")
    totals = {}  # (strategy, camera) -> [runs, field sums...]
    for run in sorted(os.listdir(logs)):
        match = RUN.match(run)
        if not match:
            continue
        for name in sorted(os.listdir(os.path.join(logs, run))):
            with open(os.path.join(logs, run, name), encoding="utf-8") as log:
                for found in LINE.finditer(log.read()):
                    key = (match.group(1), found.group(1))
                    sums = totals.setdefault(key, [0] + [0] * len(FIELDS))
                    sums[0] += 1
                    for i, value in enumerate(found.groups()[1:]):
                        sums[i + 1] += int(value)
    if not totals:
        print(f"image_counts.py: no image camera's counts in {logs}", file=sys.stderr)
        return 1
    print("| strategy | camera | runs | in view | measured | missed | of them: behind a nearer "
          "tag | cut by the border | other | seen in one image only | false ids |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for (strategy, camera), sums in sorted(totals.items()):
        count = dict(zip(FIELDS, sums[1:]))
        share = 100.0 * count["measured"] / count["in_view"] if count["in_view"] else 0.0
        print(f"| {strategy} | {camera} | {sums[0]} | {count['in_view']} | "
              f"{count['measured']} ({share:.0f} %) | {count['missed']} | "
              f"{count['occluded']} | {count['cut']} | "
              f"{count['missed'] - count['occluded'] - count['cut']} | "
              f"{count['one_image']} | {count['false_ids']} |")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) == 2 else 2)
    sys.exit(main(sys.argv[1]))
