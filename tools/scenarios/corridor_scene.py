#!/usr/bin/env python3
"""Writes a large scenario: a corridor with a landmark map on both walls and people walking.

    python3 tools/scenarios/corridor_scene.py --landmarks 256 --objects 6 > scenarios/corridor_256.yaml

The robot walks the paper's 24 steps (7 m) down the middle of a corridor 6 m wide and 14 m
long. Landmarks (a visual map: corners, posters, door frames) are spread over both walls,
0.1 to 2.5 m high, from 2 m behind the start to 5 m past the end; one object in six stands
still (a parked trolley), the others walk along the corridor or across it. Seeded, so the
file it writes is always the same; the values not set here are the paper's (docs/model.md).
"""
import argparse
import random


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--landmarks", type=int, default=256)
    parser.add_argument("--objects", type=int, default=6)
    parser.add_argument("--seed", type=int, default=15)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    name = f"corridor_{args.landmarks}"
    lines = [
        f"# {args.landmarks} landmarks on the walls of a corridor, {args.objects} objects (one in six",
        "# static). Written by tools/scenarios/corridor_scene.py "
        f"--landmarks {args.landmarks} --objects {args.objects} --seed {args.seed}:",
        "# edit that, not this. Keys not set take their defaults (scenarios/README.md).",
        f"name: {name}",
        "filter:",
        "  random_walk_sigma: 0.01   # the objects walk up to 0.06 m per step: a matched model",
        "                            # (dynamic_matched_model.yaml's), not the paper's static one",
        "landmarks:",
    ]
    for i in range(args.landmarks):
        wall = 3.9 if i % 2 == 0 else -2.1  # the path runs along y = 0.9
        x = rng.uniform(-2.0, 12.0)
        y = wall + rng.uniform(-0.05, 0.05)
        z = rng.uniform(0.1, 2.5)
        lines.append(f"  - {{id: {i + 1}, position: [{x:.3f}, {y:.3f}, {z:.3f}]}}")
    lines.append("objects:")
    for k in range(args.objects):
        x = rng.uniform(2.0, 10.0)
        y = rng.uniform(-1.5, 3.3)
        if k % 6 == 5:
            velocity = (0.0, 0.0)
        elif k % 2 == 0:
            velocity = (rng.choice([-1, 1]) * rng.uniform(0.02, 0.06), 0.0)  # along
        else:
            velocity = (0.0, rng.choice([-1, 1]) * rng.uniform(0.01, 0.03))  # across
        lines.append(
            f"  - {{id: {1000 + k}, position: [{x:.3f}, {y:.3f}, 0.9], "
            f"velocity_per_step: [{velocity[0]:.3f}, {velocity[1]:.3f}, 0.0]}}")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
