#!/usr/bin/env python3
"""docker/Dockerfile's self-contained build would build (issue 37): the compose test runs
its "prebuilt" target with CI's executables, so its default, the one users build, is
checked here without building it.

    dockerfile_check.py TOP

- its build stage installs only packages that scripts/install-deps.sh installs too (the
  tree builds with those on Debian 12: CI builds it so), for each vendor;
- it copies every folder the top-level CMakeLists.txt adds, but tests/ (off there), and
  the files CMake reads beside them;
- it builds and copies the executables CMake lists in /build/image_executables.txt (the
  top-level CMakeLists.txt writes it: `viewplan`, every service's, the latency probe);
- both stages that install packages know both vendors.
Exit 0 when all hold; 1 naming each that does not.
"""
import pathlib
import re
import sys


def stages(dockerfile):
    """{stage name: its text}; the unnamed last stage is 'final'."""
    found, name, lines = {}, None, []
    for line in dockerfile.splitlines():
        if match := re.match(r"^FROM \S+(?: AS (\S+))?", line):
            if name is not None:
                found[name] = "\n".join(lines)
            name, lines = match.group(1) or "final", []
        lines.append(line)
    found[name] = "\n".join(lines)
    return found


def apt_packages(stage, vendor):
    """The packages a stage's apt-get install line installs for one vendor."""
    joined = stage.replace("\\\n", " ")
    branch = re.search(rf"{vendor}\) vendor=\"([^\"]*)\"", joined)
    install = re.search(r"apt-get install -y --no-install-recommends([^;]*);", joined)
    if not branch or not install:
        return None
    words = install.group(1).replace("$vendor", branch.group(1)).split()
    return {word for word in words if not word.startswith("-")}


def install_deps_packages(top):
    text = (top / "scripts" / "install-deps.sh").read_text()
    block = re.search(r"packages=\((.*?)\n\)", text, re.S).group(1)
    return {word for line in block.splitlines() for word in line.split("#", 1)[0].split()}


def problems_of(top):
    dockerfile = (top / "docker" / "Dockerfile").read_text()
    found = stages(dockerfile)
    problems = []
    for stage in ("runtime", "build"):
        if stage not in found:
            problems.append(f"docker/Dockerfile has no stage '{stage}'")
    if problems:
        return problems
    deps = install_deps_packages(top)
    for vendor in ("cyclonedds", "fastdds"):
        for stage in ("runtime", "build"):
            if apt_packages(found[stage], vendor) is None:
                problems.append(f"stage '{stage}' installs nothing for {vendor}")
        extra = (apt_packages(found["build"], vendor) or set()) - deps
        if extra:
            problems.append(f"build stage ({vendor}) installs {sorted(extra)}, "
                            "which scripts/install-deps.sh does not")
    copied = set(re.findall(r"^COPY (?!--)(\S+)", found["build"], re.M))
    top_cmake = (top / "CMakeLists.txt").read_text()
    needed = {"CMakeLists.txt", "cmake"}
    needed |= set(re.findall(r"add_subdirectory\((\w+)\)", top_cmake)) - {"tests"}
    for path in sorted(needed - copied):
        problems.append(f"build stage does not copy {path}, which the build reads")
    if "image_executables.txt" not in top_cmake:
        problems.append("the top-level CMakeLists.txt does not write image_executables.txt")
    if found["build"].count("$(cat /build/image_executables.txt)") != 2:
        problems.append("build stage does not build and copy $(cat /build/image_executables.txt)")
    return problems


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    problems = problems_of(pathlib.Path(argv[1]))
    for problem in problems:
        print("FAIL", problem)
    print(f"dockerfile_check: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
