#!/usr/bin/env python3
"""The compose files and the image's executables agree with the services' own registrations.

`viewplan services` prints what each service's registration says a run has (issue 43), and
`viewplan compose` writes a run's compose file from it (issue 40):
- deploy/docker-compose.yml and deploy/docker-compose.secure.yml are `viewplan compose`'s
  output for the paper's S3 run (without and with --secure), byte for byte;
- the compose file it writes for S4 on plaza_3_cameras (three cameras, four object
  planners, the assigner) has one container per service of that run, started with the
  same executable and arguments (the recorder's --out aside), and no other but the
  supervisor;
- the image's executables (image_executables.txt, which CMake writes beside the build's
  bin/) carry every executable that a run of any strategy starts.

    compose_services_check.py VIEWPLAN TOP
"""
import difflib
import pathlib
import re
import subprocess
import sys

import yaml

STRATEGIES = ("S1", "S2", "S3", "S4")


def listed(viewplan, scenario, strategy):
    out = subprocess.run([viewplan, "services", "--scenario", str(scenario), "--strategy", strategy],
                         check=True, capture_output=True, text=True).stdout
    return [line.split() for line in out.splitlines() if line.strip()]


def with_defaults(command):
    """A compose command with each ${NAME:-default} as its default."""
    return re.sub(r"\$\{[A-Z0-9_]+:-([^}]*)\}", r"\1", command)


def without_out(words):
    if "--out" in words:
        i = words.index("--out")
        return words[:i] + words[i + 2:]
    return words


def compose_text(viewplan, top, scenario, strategy, *extra):
    return subprocess.run([viewplan, "compose", "--scenario", scenario, "--strategy", strategy, *extra],
                          check=True, capture_output=True, text=True, cwd=top).stdout


def checked_in_problems(viewplan, top):
    problems = []
    for name, extra in (("docker-compose.yml", ()), ("docker-compose.secure.yml", ("--secure",))):
        wanted = compose_text(viewplan, top, "scenarios/paper_dynamic.yaml", "S3", *extra)
        path = top / "deploy" / name
        if path.read_text() != wanted:
            diff = difflib.unified_diff(path.read_text().splitlines(), wanted.splitlines(),
                                        f"deploy/{name}", "viewplan compose", lineterm="", n=1)
            problems.append(f"deploy/{name} is not `viewplan compose --scenario "
                            f"scenarios/paper_dynamic.yaml --strategy S3 {' '.join(extra)}`'s "
                            "output (write it again with that command):\n" + "\n".join(list(diff)[:30]))
    return problems


def container_problems(viewplan, top, scenario, strategy):
    compose = yaml.safe_load(compose_text(viewplan, top, scenario, strategy))
    containers = {}
    for name, service in compose["services"].items():
        words = with_defaults(" ".join(str(service.get("command", "")).split())).split()
        if words[:2] == ["viewplan", "run"]:
            continue  # the supervisor
        containers[name] = without_out(words)
    wanted = listed(viewplan, top / scenario, strategy)
    label = f"the compose file of {strategy} on {scenario}"
    problems = []
    for name, executable, *arguments in wanted:
        if [executable, *arguments] not in containers.values():
            problems.append(f"{label} has no container running "
                            f"{' '.join([executable, *arguments])} (service {name})")
    commands = [[executable, *arguments] for _, executable, *arguments in wanted]
    for name, words in sorted(containers.items()):
        if words not in commands:
            problems.append(f"{label}'s {name} runs {' '.join(words)}, which is no service of the run")
    return problems


def executables_problems(viewplan, top):
    listing = pathlib.Path(viewplan).resolve().parent.parent / "image_executables.txt"
    image = {line.strip() for line in listing.read_text().splitlines() if line.strip()}
    needed = set()
    for scenario in sorted((top / "scenarios").glob("paper_*.yaml")):
        for strategy in STRATEGIES:
            needed |= {executable for _, executable, *_ in listed(viewplan, scenario, strategy)}
    return [f"{listing} lacks {name}, which a run starts" for name in sorted(needed - image)]


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    viewplan, top = argv[1], pathlib.Path(argv[2])
    problems = (checked_in_problems(viewplan, top)
                + container_problems(viewplan, top, "scenarios/paper_dynamic.yaml", "S3")
                + container_problems(viewplan, top, "scenarios/plaza_3_cameras.yaml", "S4")
                + executables_problems(viewplan, top))
    for problem in problems:
        print("FAIL", problem)
    print(f"compose_services_check: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
