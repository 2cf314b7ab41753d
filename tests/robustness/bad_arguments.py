#!/usr/bin/env python3
"""Bad command lines: every usage error of `viewplan` and of the service executables exits
with 2 and says what was wrong in a line, before anything runs; `--bin-dir-for` takes a
service of the run or a kind of them, and nothing else.

    bad_arguments.py VIEWPLAN_BIN_DIR DOMAIN

Each case was found trying the tool as a new user would (issue 18, item 8): a negative
seed wrapped into 18446744073709551613, CLI11's own exit code 105 for a failed check,
`--bin-dir-for bogus=/tmp` and `--bin-dir-for camera=DIR` run as if nothing were said,
and an unwritable `--out` found by the recorder after every service had started.
"""
import os
import subprocess
import sys
import tempfile

bin_dir, domain = sys.argv[1], sys.argv[2]
viewplan = os.path.join(bin_dir, "viewplan")
failures = []


def check(name, command, code, mentions=(), absent=(), cwd=None, env=None, unmentioned=()):
    """Runs `command` (with `env` added to a clean copy of this environment); its exit code
    must be `code` and its stderr name every mention and none of `unmentioned`."""
    environment = {k: v for k, v in os.environ.items()
                   if not k.startswith("VIEWPLAN_") and k != "ROS_DOMAIN_ID"}
    environment.update(env or {})
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=60, cwd=cwd,
                              env=environment)
    except subprocess.TimeoutExpired:
        failures.append(f"{name}: did not exit within 60 s")
        return
    problems = []
    if done.returncode != code:
        problems.append(f"exit code {done.returncode}, expected {code}")
    for mention in mentions:
        if mention not in done.stderr:
            problems.append(f"stderr does not mention '{mention}'")
    for mention in unmentioned:
        if mention in done.stderr:
            problems.append(f"stderr mentions '{mention}'")
    for path in absent:
        if os.path.exists(path):
            problems.append(f"{path} was created")
    if problems:
        failures.append(f"{name}: " + "; ".join(problems) + f"\n    stderr: {done.stderr[:500]}")
    else:
        print(f"ok   {name}: {done.stderr.strip().splitlines()[0] if done.stderr.strip() else ''}")


with tempfile.TemporaryDirectory() as work:
    out = os.path.join(work, "out")
    run = [viewplan, "run", "--quiet", "--no-figures", "--out", out]
    inproc = run + ["--transport", "inproc"]
    dds = run + ["--domain", domain]

    check("negative seed", inproc + ["--seed", "-3"], 2, ["--seed", "-3"], [out])
    check("negative first seed", [viewplan, "compare", "--first-seed", "-1", "--out", out], 2,
          ["--first-seed"], [out])
    check("seed that is not a number", inproc + ["--seed", "one"], 2, ["--seed"], [out])
    check("unknown option", inproc + ["--bogus"], 2, ["--bogus"], [out])
    check("value out of range", inproc + ["--domain", "500"], 2, ["--domain"], [out])
    check("help", [viewplan, "run", "--help"], 0)
    services = {  # each with its required options, so that --bogus is the one error
        "world": [], "camera": ["--name", "wide"], "estimator": [], "planner": ["--task", "sl"],
        "recorder": [], "latency_probe": ["--role", "send", "--domain", domain, "--bytes", "100"],
    }
    for service, required in services.items():
        check(f"viewplan_{service}: unknown option",
              [os.path.join(bin_dir, f"viewplan_{service}")] + required + ["--bogus"], 2,
              ["--bogus"])
    check("viewplan_camera: missing option", [os.path.join(bin_dir, "viewplan_camera")], 2,
          ["--name"])

    # A bad value read from the environment names the variable, not the option it stands
    # for (issue 41): the user set the variable, and may never have seen the option.
    world = os.path.join(bin_dir, "viewplan_world")
    check("ROS_DOMAIN_ID out of range", [world], 2, ["ROS_DOMAIN_ID", "300"],
          env={"ROS_DOMAIN_ID": "300"}, unmentioned=["--domain"])
    check("VIEWPLAN_DOMAIN out of range", [world], 2, ["VIEWPLAN_DOMAIN", "500"],
          env={"VIEWPLAN_DOMAIN": "500", "ROS_DOMAIN_ID": "7"}, unmentioned=["--domain"])
    check("VIEWPLAN_SEED negative", [world], 2, ["VIEWPLAN_SEED", "-3"],
          env={"VIEWPLAN_SEED": "-3"}, unmentioned=["--seed"])
    check("VIEWPLAN_SEED not a number", [world], 2, ["VIEWPLAN_SEED", "one"],
          env={"VIEWPLAN_SEED": "one"}, unmentioned=["--seed"])
    check("VIEWPLAN_RATE not a number", [world], 2, ["VIEWPLAN_RATE"],
          env={"VIEWPLAN_RATE": "fast"}, unmentioned=["--rate"])
    # The command line wins over the variable, and its errors name the option.
    check("--domain on the command line over VIEWPLAN_DOMAIN", [world, "--domain", "500"], 2,
          ["--domain"], env={"VIEWPLAN_DOMAIN": "3"}, unmentioned=["VIEWPLAN_DOMAIN"])
    check("--seed on the command line, VIEWPLAN_SEED not read",
          [world, "--seed", "3", "--domain", "500"], 2, ["--domain"],
          env={"VIEWPLAN_SEED": "one"}, unmentioned=["VIEWPLAN_SEED"])

    check("--bin-dir-for an unknown service", dds + ["--bin-dir-for", "bogus=/tmp"], 2,
          ["bogus", "camera/wide", "planner/sl", "kind"], [out])
    check("--bin-dir-for without a folder", dds + ["--bin-dir-for", "camera"], 2,
          ["SERVICE=DIR"], [out])
    check("--bin-dir-for on an in-process run",
          inproc + ["--bin-dir-for", "camera=/tmp"], 2, ["--bin-dir-for"], [out])
    # A kind covers its instances: both cameras come from the folder, and fail to start.
    check("--bin-dir-for a kind", dds + ["--bin-dir-for", "camera=/nonexistent"], 1,
          ["camera/wide", "/nonexistent/viewplan_camera"])
    # An instance's own entry wins over its kind's: camera/wide starts, camera/tele fails.
    check("--bin-dir-for an instance over its kind",
          dds + ["--bin-dir-for", "camera=/nonexistent", "--bin-dir-for",
                 f"camera/wide={bin_dir}"], 1, ["camera/tele", "/nonexistent/viewplan_camera"])

    blocked = os.path.join(work, "a-file")
    with open(blocked, "w", encoding="utf-8") as f:
        f.write("not a folder\n")
    unwritable = os.path.join(blocked, "out")
    check("--out under a file", [viewplan, "run", "--transport", "inproc", "--quiet",
                                 "--out", unwritable], 2, ["results folder", unwritable])
    check("compare --out under a file", [viewplan, "compare", "--seeds", "1",
                                         "--out", unwritable], 2, ["results folder", unwritable])

if failures:
    print(f"\n{len(failures)} failure(s):")
    for failure in failures:
        print("FAIL " + failure)
    sys.exit(1)
print("\nevery bad command line refused as documented")
