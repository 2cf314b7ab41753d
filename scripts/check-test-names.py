#!/usr/bin/env python3
"""Every CTest test is named <room>_<what> (tests/README.md, "Test names"): the room is the
folder of tests/ that holds its source or script, or `lint` for a check of the source tree;
and tests/README.md's table lists every folder of tests/.

  scripts/check-test-names.py CTEST BUILD_DIR   (run by the test lint_test_names)
"""
import pathlib
import re
import subprocess
import sys


def main(ctest: str, build_dir: str) -> int:
    top = pathlib.Path(__file__).resolve().parent.parent
    rooms = sorted(p.name for p in (top / "tests").iterdir() if p.is_dir())
    listed = subprocess.run([ctest, "-N"], cwd=build_dir, capture_output=True, text=True,
                            check=True).stdout
    names = re.findall(r"^\s*Test\s+#\d+: (\S+)", listed, re.MULTILINE)
    if not names:
        print(f"check-test-names: no tests listed in {build_dir}")
        return 1
    problems = [f"test {name}: its room '{name.split('_')[0]}' is not a folder of tests/ "
                f"nor lint" for name in names
                if name.split("_")[0] not in rooms + ["lint"] or "_" not in name]
    readme = (top / "tests" / "README.md").read_text()
    problems += [f"tests/README.md: no row for the folder {room}/" for room in rooms
                 if f"| `{room}/` |" not in readme]
    for problem in problems:
        print(problem)
    print(f"check-test-names: {len(names)} tests, {len(rooms)} folders, "
          f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
