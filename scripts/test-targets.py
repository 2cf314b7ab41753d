#!/usr/bin/env python3
"""The build targets that the tests of some labels need, for building only those.

    scripts/test-targets.py BUILD_DIR LABEL_REGEX

Reads the configured tree's CTestTestfile.cmake files (as ctest would) and prints, one a
line, every Ninja output that a test whose labels match LABEL_REGEX (as `ctest -L` matches
them) names on its command line, and the executables of BUILD_DIR/bin that a test names
as a folder. Ninja builds what those link and depend on (`viewplan` depends on the
services it starts). scripts/test-all.sh builds the ASan tree so:
`cmake --build DIR --target $(scripts/test-targets.py DIR REGEX)`.
"""
import pathlib
import re
import subprocess
import sys

ADD_TEST = re.compile(r'^add_test\(\[=\[(?P<name>[^\]]+)\]=\] (?P<args>.*)\)$')
PROPERTIES = re.compile(r'^set_tests_properties\(\[=\[(?P<name>[^\]]+)\]=\] PROPERTIES (?P<props>.*)\)$')
QUOTED = re.compile(r'"((?:[^"\\]|\\.)*)"')


def read_tests(build):
    """{test name: (its command's words, its labels)} over every CTestTestfile.cmake."""
    commands, labels = {}, {}
    for testfile in sorted(build.rglob("CTestTestfile.cmake")):
        for line in testfile.read_text().splitlines():
            if match := ADD_TEST.match(line):
                commands[match["name"]] = QUOTED.findall(match["args"])
            elif match := PROPERTIES.match(line):
                words = QUOTED.findall(match["props"])
                props = re.findall(r'(\w+) "', match["props"])
                found = dict(zip(props, words))
                labels[match["name"]] = found.get("LABELS", "").split(";")
    return {name: (words, labels.get(name, [])) for name, words in commands.items()}


def ninja_outputs(build):
    listing = subprocess.run(["ninja", "-C", str(build), "-t", "targets", "all"],
                             capture_output=True, text=True, check=True).stdout
    return {line.split(": ")[0] for line in listing.splitlines() if ": " in line}


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    build, wanted = pathlib.Path(argv[1]).resolve(), re.compile(argv[2])
    outputs = ninja_outputs(build)
    in_bin = {out for out in outputs if out.startswith("bin/") and "/" not in out[4:]}
    targets = set()
    selected = 0
    for words, labels in read_tests(build).values():
        if not any(wanted.search(label) for label in labels):
            continue
        selected += 1
        for word in words:
            for token in re.split(r"[=,;]", word):
                path = pathlib.Path(token)
                if path.is_absolute() and path.is_relative_to(build):
                    relative = str(path.relative_to(build))
                    if relative in outputs:
                        targets.add(relative)
                    elif relative == "bin":  # a test given the folder runs what is in it
                        targets |= in_bin
    if selected == 0:
        print(f"test-targets: no test of {build} has a label matching '{argv[2]}'", file=sys.stderr)
        return 1
    print("\n".join(sorted(targets)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
