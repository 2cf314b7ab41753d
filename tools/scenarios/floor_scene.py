#!/usr/bin/env python3
"""Writes a large scenario of realistic density: a building floor of parallel corridors,
with a landmark map on every wall and people walking where the robot walks (issue 38).

    python3 tools/scenarios/floor_scene.py --landmarks 1000 > scenarios/floor_1000.yaml

The floor has corridors 4 m wide and --corridor-length long along x, one every --spacing
metres across (the rooms in between), with --density landmarks per metre of wall (two walls
a corridor) until --landmarks are placed: a larger map adds corridors, not landmarks per
metre, and maps of one seed share their first corridors landmark for landmark, so that
what the robot can reach is the same in each. The robot walks --steps steps down the first corridor
(y = 0.9, the paper's start). --people walk along it and across it near the robot, at 1 to
4 cm per step; the filters' random walk is matched to them. The cameras get the range of
docs/model.md's rule (depth sigma 0.25 m: wide 4.9 m, tele 15.4 m), which with the default
spacing (18 m) reaches no other corridor. Seeded: the file it writes is always the same.
Keys not set here are the paper's (docs/model.md).
"""
import argparse
import math
import random

WIDTH = 4.0  # corridor width [m]


def corridor_lines(args):
    """The landmark lines: corridor k has its centre at y = 0.9 + lane * spacing (lanes 0, 1,
    -1, 2, ...), walls at +-WIDTH/2, from x = -5 m, --corridor-length long, each drawn from
    its own seeded stream: every map of the same seed has the same first corridors, and a
    larger one only adds corridors (the last one may be partly filled)."""
    per_corridor = int(2 * args.density * args.corridor_length)
    corridors = math.ceil(args.landmarks / per_corridor)
    lines, placed = [], 0
    for k in range(corridors):
        rng = random.Random(args.seed * 1000 + k)
        lane = (k + 1) // 2 * (1 if k % 2 else -1)
        centre = 0.9 + lane * args.spacing
        for i in range(min(per_corridor, args.landmarks - placed)):
            wall = centre + (WIDTH / 2 if i % 2 == 0 else -WIDTH / 2)
            x = rng.uniform(-5.0, -5.0 + args.corridor_length)
            y = wall + rng.uniform(-0.05, 0.05)
            z = rng.uniform(0.1, 2.5)
            placed += 1
            lines.append(f"  - {{id: {placed}, position: [{x:.3f}, {y:.3f}, {z:.3f}]}}")
    return lines, corridors


def people_lines(args, rng):
    """People near the robot's path, walking along the corridor or across it."""
    lines = []
    path_end = args.steps * 0.30
    for k in range(args.people):
        x = rng.uniform(1.0, path_end + 2.0)
        y = rng.uniform(0.9 - WIDTH / 2 + 0.3, 0.9 + WIDTH / 2 - 0.3)
        if k % 2 == 0:
            velocity = (rng.choice([-1, 1]) * rng.uniform(0.01, 0.04), 0.0)  # along
        else:
            velocity = (0.0, rng.choice([-1, 1]) * rng.uniform(0.01, 0.02))  # across
        lines.append(f"  - {{id: {100000 + k}, position: [{x:.3f}, {y:.3f}, 1.6], "
                     f"velocity_per_step: [{velocity[0]:.3f}, {velocity[1]:.3f}, 0.0]}}")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--landmarks", type=int, default=1000)
    parser.add_argument("--people", type=int, default=8)
    parser.add_argument("--density", type=float, default=4.0, help="landmarks per metre of wall")
    parser.add_argument("--corridor-length", type=float, default=40.0, help="[m]")
    parser.add_argument("--spacing", type=float, default=18.0, help="between corridors [m]")
    parser.add_argument("--steps", type=int, default=60, help="the robot's steps (0.3 m each)")
    parser.add_argument("--seed", type=int, default=38)
    parser.add_argument("--name", default=None)
    parser.add_argument("--wide-range", type=float, default=4.9, help="[m] (docs/model.md's rule)")
    parser.add_argument("--tele-range", type=float, default=15.4, help="[m] (docs/model.md's rule)")
    args = parser.parse_args()
    landmarks, corridors = corridor_lines(args)
    people = people_lines(args, random.Random(args.seed))
    command = (f"tools/scenarios/floor_scene.py --landmarks {args.landmarks} --people {args.people} "
               f"--density {args.density:g} --corridor-length {args.corridor_length:g} "
               f"--spacing {args.spacing:g} --steps {args.steps} --seed {args.seed}"
               + (f" --name {args.name}" if args.name else "")
               + (f" --wide-range {args.wide_range:g}" if args.wide_range != 4.9 else "")
               + (f" --tele-range {args.tele_range:g}" if args.tele_range != 15.4 else ""))
    lines = [
        f"# A building floor (issue 38): {corridors} corridors of {args.corridor_length:g} m, {args.spacing:g} m",
        f"# apart, {args.landmarks} landmarks ({args.density:g} per metre of wall), {args.people} people",
        "# walking. Written by", f"#   {command}",
        "# edit that, not this. Keys not set take their defaults (scenarios/README.md).",
        f"name: {args.name or f'floor_{args.landmarks}'}",
        "walk:",
        f"  steps: {args.steps}",
        "cameras:",
        f"  wide: {{max_range: {args.wide_range:g}}}    # docs/model.md's rule: depth sigma 0.25 m",
        f"  tele: {{max_range: {args.tele_range:g}}}",
        "filter:",
        "  random_walk_sigma: 0.03   # matched to the people (up to 4 cm per step)",
        "landmarks:",
        *landmarks,
        "objects:",
        *people,
    ]
    print("\n".join(lines))


if __name__ == "__main__":
    main()
