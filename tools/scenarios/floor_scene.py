#!/usr/bin/env python3
"""Writes a large scenario of realistic density: a building floor of corridor loops, with a
landmark map on every wall and people walking where the robot walks (issue 38).

    python3 tools/scenarios/floor_scene.py --landmarks 1000 > scenarios/floor_1000.yaml

Each loop is a corridor 4 m wide around a block of rooms: its centre line a rectangle
--loop-steps A B robot steps (0.3 m each) long and wide, walked anticlockwise, with
--density landmarks per metre of wall (the outer and the inner wall) until --landmarks are
placed: a larger map adds loops, one every --spacing metres of wall to wall across, not
landmarks per metre, and maps of one seed share their first loops landmark for landmark,
so that what the robot can reach is the same in each (the last loop may be partly
filled). The robot starts on the first loop's centre line (y = 0.9, the paper's start),
walks --steps steps, and its route goes on round the loop (`walk.route`: a left turn at
each corner) for as long as any run makes it walk; the world's route follower
(`walk.follow_route`) steers each step back to it, so a long run stays on the loop
(docs/model.md). --people walk along and across its first leg near the
robot, at 1 to 4 cm per step; the filters' random walk is matched to them. The cameras
get the range of docs/model.md's rule (depth sigma 0.25 m: wide 4.9 m, tele 15.4 m),
which with the default spacing (18 m) reaches no other loop. Seeded: the file it writes
is always the same. Keys not set here are the paper's (docs/model.md).
"""
import argparse
import math
import random

WIDTH = 4.0  # corridor width [m]
STEP = 0.30  # the robot's step [m] (the paper's)


def walls(args, origin_y):
    """A loop's walls as segments ((x0, y0), (x1, y1)): the outer rectangle WIDTH/2 outside
    its centre line, the inner one WIDTH/2 inside."""
    length, width = (n * STEP for n in args.loop_steps)
    segments = []
    for offset in (WIDTH / 2, -WIDTH / 2):  # outer, inner
        x0, y0 = -offset, origin_y - offset
        x1, y1 = length + offset, origin_y + width + offset
        segments += [((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)),
                     ((x0, y1), (x0, y0))]
    return segments


def loop_lines(args):
    """The landmark lines: loop k lies across from the first (y offsets 0, +, -, 2+, ...),
    each drawn from its own seeded stream, uniformly along its walls."""
    length, width = (n * STEP for n in args.loop_steps)
    per_loop = int(round(args.density * 4.0 * (length + width)))  # outer + inner perimeter
    loops = math.ceil(args.landmarks / per_loop)
    lines, placed = [], 0
    for k in range(loops):
        rng = random.Random(args.seed * 1000 + k)
        lane = (k + 1) // 2 * (1 if k % 2 else -1)
        segments = walls(args, 0.9 + lane * (width + WIDTH + args.spacing))
        lengths = [math.dist(a, b) for a, b in segments]
        for _ in range(min(per_loop, args.landmarks - placed)):
            (ax, ay), (bx, by) = rng.choices(segments, weights=lengths)[0]
            t = rng.random()
            jitter = rng.uniform(-0.05, 0.05)  # off the wall, across it
            x = ax + t * (bx - ax) + (jitter if ax == bx else 0.0)
            y = ay + t * (by - ay) + (jitter if ay == by else 0.0)
            z = rng.uniform(0.1, 2.5)
            placed += 1
            lines.append(f"  - {{id: {placed}, position: [{x:.3f}, {y:.3f}, {z:.3f}]}}")
    return lines, loops


def people_lines(args, rng):
    """People near the robot's path, walking along the corridor or across it."""
    lines = []
    path_end = min(args.steps, args.loop_steps[0]) * STEP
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
    parser.add_argument("--loop-steps", type=int, nargs=2, default=[134, 75], metavar=("A", "B"),
                        help="a loop's centre line, steps long and across (0.3 m each)")
    parser.add_argument("--spacing", type=float, default=18.0, help="between loops, wall to wall [m]")
    parser.add_argument("--steps", type=int, default=60, help="the robot's steps (0.3 m each)")
    parser.add_argument("--seed", type=int, default=38)
    parser.add_argument("--name", default=None)
    parser.add_argument("--wide-range", type=float, default=4.9, help="[m] (docs/model.md's rule)")
    parser.add_argument("--tele-range", type=float, default=15.4, help="[m] (docs/model.md's rule)")
    args = parser.parse_args()
    if min(args.loop_steps) * STEP <= WIDTH:
        parser.error("--loop-steps: a loop must be wider than its corridor (4 m)")
    landmarks, loops = loop_lines(args)
    people = people_lines(args, random.Random(args.seed))
    length, width = (n * STEP for n in args.loop_steps)
    command = (f"tools/scenarios/floor_scene.py --landmarks {args.landmarks} --people {args.people} "
               f"--density {args.density:g} --loop-steps {args.loop_steps[0]} {args.loop_steps[1]} "
               f"--spacing {args.spacing:g} --steps {args.steps} --seed {args.seed}"
               + (f" --name {args.name}" if args.name else "")
               + (f" --wide-range {args.wide_range:g}" if args.wide_range != 4.9 else "")
               + (f" --tele-range {args.tele_range:g}" if args.tele_range != 15.4 else ""))
    lines = [
        f"# A building floor (issue 38): {loops} corridor loop{'s' if loops > 1 else ''} of {length:g} m by {width:g} m, "
        f"{args.spacing:g} m apart,",
        f"# {args.landmarks} landmarks ({args.density:g} per metre of wall), {args.people} people walking;"
        " the robot's route is the first loop. Written by", f"#   {command}",
        "# edit that, not this. Keys not set take their defaults (scenarios/README.md).",
        f"name: {args.name or f'floor_{args.landmarks}'}",
        "walk:",
        f"  steps: {args.steps}",
        f"  route:  # the first loop, anticlockwise, round and round",
        *[f"    - {{steps: {n}, turn_deg: 90}}" for n in (*args.loop_steps, *args.loop_steps)],
        "  follow_route: true  # each step steered back to the route (docs/model.md)",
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
