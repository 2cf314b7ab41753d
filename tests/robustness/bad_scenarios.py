#!/usr/bin/env python3
"""Bad scenario files: each must end `viewplan run` and a service executable with exit
code 2 and one clear error naming the file (and, where there is one, the key and the
value), before anything is written: no results folder at all, so none that looks complete.

    bad_scenarios.py VIEWPLAN_BIN_DIR VALID_SCENARIO

The cases are the valid scenario with one thing broken (a missing key, a wrong type, a
negative variance, a zero aperture, a landmark at the camera, ...), plus empty files,
binary garbage and truncations made from fixed seeds, so a failure can be replayed.
"""
import os
import random
import re
import subprocess
import sys
import tempfile

bin_dir, valid_path = sys.argv[1], sys.argv[2]
with open(valid_path, encoding="utf-8") as f:
    valid = f.read()


def replaced(pattern, replacement):
    """The valid file with the first match of `pattern` (a regex) replaced."""
    text, count = re.subn(pattern, replacement, valid, count=1, flags=re.MULTILINE)
    assert count == 1, f"the valid scenario has no '{pattern}'"
    return text


# (name, file content, what the error must mention besides the file name)
CASES = [
    ("empty file", "", ["empty"]),
    ("only a comment", "# nothing here\n", ["empty"]),
    ("a list, not a map", "- 1\n- 2\n", []),
    # A YAML complex key (scripts/fuzz.sh found it: yaml-cpp's bad conversion escaped).
    ("a key that is a list", replaced(r"^walk:\n", "? - a\n: 1\nwalk:\n"),
     ["the document", "a list or a mapping, not a name"]),
    ("a key that is a mapping", replaced(r"^walk:\n", "walk:\n  ? {a: 1}\n  : 2\n"),
     ["walk", "a list or a mapping, not a name"]),
    ("landmark without id",
     replaced(r"\{id: 1, position", "{position"), ["landmarks[0].id", "required"]),
    ("landmark without position",
     replaced(r"\{id: 2, position: \[2\.0, -2\.0, 0\.5\]\}", "{id: 2}"),
     ["landmarks[1].position", "required"]),
    ("steps is text", replaced(r"steps: 24", "steps: many"), ["walk.steps", "many"]),
    ("steps is a fraction", replaced(r"steps: 24", "steps: 2.5"), ["walk.steps", "2.5"]),
    ("position has two numbers",
     replaced(r"position: \[1\.0, 4\.0, 0\.5\]", "position: [1.0, 4.0]"),
     ["landmarks[0].position"]),
    ("position is text",
     replaced(r"position: \[1\.0, 4\.0, 0\.5\]", "position: here"),
     ["landmarks[0].position", "here"]),
    ("cameras is a list", replaced(r"^cameras:\n", "cameras: [1, 2]\nunused:\n"), ["cameras"]),
    ("negative step variance",
     replaced(r"step_sigma_xy: 0\.005", "step_sigma_xy: -0.005"),
     ["walk.step_sigma_xy", "-0.005"]),
    ("negative landmark sigma",
     replaced(r"landmark_sigma: 0\.02", "landmark_sigma: -1"), ["filter.landmark_sigma", "-1"]),
    ("negative pixel sigma",
     replaced(r"pixel_sigma: 0\.5", "pixel_sigma: -0.5"), ["cameras.wide.pixel_sigma", "-0.5"]),
    ("negative camera range",
     replaced(r"pixel_sigma: 0\.5", "pixel_sigma: 0.5\n    max_range: -3"), ["cameras.wide.max_range", "-3"]),
    ("zero camera range",
     replaced(r"pixel_sigma: 0\.5", "pixel_sigma: 0.5\n    max_range: 0"), ["cameras.wide.max_range", "0"]),
    ("camera range not a number",
     replaced(r"pixel_sigma: 0\.5", "pixel_sigma: 0.5\n    max_range: far"), ["cameras.wide.max_range", "far"]),
    ("camera range .nan",
     replaced(r"pixel_sigma: 0\.5", "pixel_sigma: 0.5\n    max_range: .nan"), ["cameras.wide.max_range"]),
    ("zero aperture",
     replaced(r"aperture_deg: 60", "aperture_deg: 0"), ["cameras.wide.aperture_deg", "0"]),
    ("not-a-number step length",
     replaced(r"step_length: 0\.30", "step_length: .nan"), ["walk.step_length", ".nan"]),
    ("infinite head height",
     replaced(r"head_height: 1\.5", "head_height: .inf"), ["walk.head_height", ".inf"]),
    ("unknown key", replaced(r"steps: 24", "stpes: 24"), ["walk.stpes", "unknown key"]),
    ("unknown strategy policy",
     replaced(r"task_policy: relative_gain", "task_policy: coin_flip"),
     ["planner.task_policy", "coin_flip"]),
    ("unknown S2 object views",
     replaced(r"task_policy: relative_gain", "task_policy: relative_gain\n  s2_object_views: both"),
     ["planner.s2_object_views", "both"]),
    ("unknown object weighting",
     replaced(r"task_policy: relative_gain", "task_policy: relative_gain\n  object_weighting: loudest"),
     ["planner.object_weighting", "loudest"]),
    ("duplicate feature id",
     replaced(r"\{id: 2, position", "{id: 1, position"), ["landmarks[1].id", "duplicates"]),
    ("landmark at the camera head",
     replaced(r"position: \[1\.0, 4\.0, 0\.5\]", "position: [0.0, 1.0, 1.5]"),
     ["feature 1", "camera head"]),
    ("empty pan interval",
     replaced(r"pan_deg: \[-150, 150\]", "pan_deg: [150, -150]"), ["planner.pan_deg"]),
    ("tab-broken YAML", replaced(r"^walk:\n  steps", "walk:\n\tsteps"), ["not valid YAML"]),
    ("unterminated list", valid[: valid.index("[0.0, 0.9") + 6], ["not valid YAML"]),
]
for seed in range(6):  # binary garbage
    rng = random.Random(seed)
    CASES.append((f"binary garbage, seed {seed}",
                  bytes(rng.randrange(256) for _ in range(rng.randrange(1, 4096))), []))
for seed in range(4):  # the valid file cut inside a flow list: never valid YAML
    rng = random.Random(100 + seed)
    opens = [m.start() for m in re.finditer(r"^[^#\n]*?\[", valid, re.MULTILINE)]
    opens = [valid.index("[", start) for start in opens]  # outside comments
    cut = rng.choice(opens) + 2
    CASES.append((f"cut at byte {cut}", valid[:cut], ["not valid YAML"]))

failures = []
with tempfile.TemporaryDirectory() as work:
    for index, (name, content, mentions) in enumerate(CASES):
        path = os.path.join(work, f"case{index:02d}.yaml")
        with open(path, "wb") as f:
            f.write(content if isinstance(content, bytes) else content.encode("utf-8"))
        out = os.path.join(work, f"out{index:02d}")
        commands = {
            "viewplan run": [os.path.join(bin_dir, "viewplan"), "run", "--transport", "inproc",
                             "--scenario", path, "--out", out, "--no-figures", "--quiet"],
            "viewplan_estimator": [os.path.join(bin_dir, "viewplan_estimator"),
                                   "--scenario", path, "--domain", "231"],
        }
        for who, command in commands.items():
            try:
                done = subprocess.run(command, capture_output=True, text=True, timeout=30,
                                      errors="replace")
            except subprocess.TimeoutExpired:
                failures.append(f"{name}: {who} did not exit within 30 s")
                continue
            problems = []
            if done.returncode != 2:
                problems.append(f"exit code {done.returncode}, expected 2")
            error = done.stderr.strip()
            for mention in [path] + mentions:
                if mention not in error:
                    problems.append(f"the error does not mention '{mention}'")
            if "\n" in error:
                problems.append("more than one line of error")
            if not error.isprintable():
                problems.append("the error has unprintable characters")
            if os.path.exists(out):
                problems.append(f"{out} was created")
            if problems:
                failures.append(f"{name} ({who}): " + "; ".join(problems) +
                                f"\n    stderr: {error[:400]}")
            elif who == "viewplan run":
                print(f"ok   {name}: {error}")

if failures:
    print(f"\n{len(failures)} failure(s):")
    for failure in failures:
        print("FAIL " + failure)
    sys.exit(1)
print(f"\nall {len(CASES)} bad scenario files rejected with exit code 2")
