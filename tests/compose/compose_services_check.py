#!/usr/bin/env python3
"""The hand-written lists of a run's services agree with the services' own registrations.

`viewplan services` prints what each service's registration says a run has (issue 43):
- deploy/docker-compose.yml (an S3 run on the paper's scene, its planners' tasks set by
  VIEWPLAN_PLANNER_1/2) has one container per service of that run, started with the same
  executable and arguments (the recorder's --out aside), and no other but the supervisor;
- docker/executables.txt carries every executable that a run of any strategy starts.

    compose_services_check.py VIEWPLAN TOP
"""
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


def compose_problems(viewplan, top):
    compose = yaml.safe_load((top / "deploy" / "docker-compose.yml").read_text())
    containers = {}
    for name, service in compose["services"].items():
        words = with_defaults(" ".join(str(service.get("command", "")).split())).split()
        if words[:2] == ["viewplan", "run"]:
            continue  # the supervisor
        containers[name] = without_out(words)
    wanted = listed(viewplan, top / "scenarios" / "paper_dynamic.yaml", "S3")
    problems = []
    for name, executable, *arguments in wanted:
        if [executable, *arguments] not in containers.values():
            problems.append(f"deploy/docker-compose.yml has no container running "
                            f"{' '.join([executable, *arguments])} (service {name})")
    commands = [[executable, *arguments] for _, executable, *arguments in wanted]
    for name, words in sorted(containers.items()):
        if words not in commands:
            problems.append(f"deploy/docker-compose.yml's {name} runs {' '.join(words)}, "
                            "which is no service of the run")
    return problems


def executables_problems(viewplan, top):
    image = {line.strip() for line in (top / "docker" / "executables.txt").read_text().splitlines()
             if line.strip() and not line.startswith("#")}
    needed = set()
    for scenario in sorted((top / "scenarios").glob("paper_*.yaml")):
        for strategy in STRATEGIES:
            needed |= {executable for _, executable, *_ in listed(viewplan, scenario, strategy)}
    return [f"docker/executables.txt lacks {name}, which a run starts" for name in sorted(needed - image)]


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    viewplan, top = argv[1], pathlib.Path(argv[2])
    problems = compose_problems(viewplan, top) + executables_problems(viewplan, top)
    for problem in problems:
        print("FAIL", problem)
    print(f"compose_services_check: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
