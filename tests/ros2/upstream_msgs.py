#!/usr/bin/env python3
"""Writes ROS 2's upstream .msg definitions as a <pkg>/msg/<Type>.msg tree, for the tests
that check the project's wire types against ROS 2's own (msg_to_idl.py, type_hash_test.py,
rosidl_check.py).

    upstream_msgs.py PACKAGE_DIR DISTRO OUT_DIR

PACKAGE_DIR is npm's @foxglove/rosmsg-msgs-common (tests/ros2/upstream/, installed by
scripts/install-deps.sh). Its msgdefs/<DISTRO>/<pkg>/msg/<Type>.msg holds the upstream
file's text followed by the definitions it uses, each after a line of 80 '=' (the
concatenated form of MCAP's ros2msg schemas); the part before the first such line is the
upstream file itself (checked: byte for byte ROS 2 Jazzy's common_interfaces,
rcl_interfaces and geometry2 .msg files for the 26 types the tests use). Exits 1, naming
what is missing, when the package is not installed.
"""
import pathlib
import sys

SEPARATOR = "=" * 80


def upstream_text(concatenated):
    """The first definition of a concatenated .msg: the upstream file, trailing blank lines cut."""
    lines = concatenated.split("\n")
    if SEPARATOR in lines:
        lines = lines[: lines.index(SEPARATOR)]
    while lines and not lines[-1].strip():
        lines.pop()
    return "\n".join(lines) + "\n"


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    package, distro, out = pathlib.Path(argv[1]), argv[2], pathlib.Path(argv[3])
    source = package / "msgdefs" / distro
    if not source.is_dir():
        print(f"upstream_msgs.py: {source} not found: run scripts/install-deps.sh "
              f"(npm installs @foxglove/rosmsg-msgs-common into tests/ros2/upstream)",
              file=sys.stderr)
        return 1
    count = 0
    for msg in sorted(source.glob("*/msg/*.msg")):
        target = out / msg.relative_to(source)
        target.parent.mkdir(parents=True, exist_ok=True)
        text = upstream_text(msg.read_text())
        if not target.exists() or target.read_text() != text:
            target.write_text(text)
        count += 1
    print(f"upstream_msgs.py: {count} ROS 2 {distro} .msg files in {out}")
    return 0 if count else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
