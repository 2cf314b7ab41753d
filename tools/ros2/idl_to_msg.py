#!/usr/bin/env python3
"""Writes the ROS 2 interface package of the project's own types from idl/.

    idl_to_msg.py [--check]

idl/viewplan_msgs/msg/*.idl -> ros2/viewplan_msgs/msg/*.msg (the package's package.xml
and CMakeLists.txt are kept by hand beside them). rosidl turns each .msg back into
`viewplan_msgs::msg::dds_::Type_` with the same fields in the same order, and constants
into `Type_Constants`, which is what idl/ defines; tests/ros2/interface_package_test.py
checks that the two agree field for field. With --check, writes nothing and exits 1 if a
.msg file would change.
"""
import os
import sys

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(TOP, "cmake"))
import viewplan_idlgen  # noqa: E402
from viewplan_rosmsg import MSG_TYPES, msg_type  # noqa: E402


def comments_of(path):
    """The IDL's leading // comment lines, as .msg comments."""
    lines = []
    with open(path) as file:
        for line in file:
            if not line.startswith("//"):
                break
            lines.append("#" + line[2:].rstrip())
    return lines


def render(idl_file, path):
    package = "viewplan_msgs"
    (struct,) = idl_file.structs
    lines = comments_of(path)
    lines.append("# Generated from idl/" + idl_file.rel + " by tools/ros2/idl_to_msg.py.")
    lines.append("")
    for const in idl_file.consts:
        lines.append(f"{MSG_TYPES[const.type]} {const.name}={const.value}")
    if idl_file.consts:
        lines.append("")
    for fld in struct.fields:
        type_name = msg_type(fld.type, package)
        if fld.array:
            type_name += f"[{fld.array}]"
        lines.append(f"{type_name} {fld.name}")
    return "\n".join(lines) + "\n"


def main(argv):
    check = "--check" in argv
    idl_root = os.path.join(TOP, "idl")
    out_dir = os.path.join(TOP, "ros2", "viewplan_msgs", "msg")
    rels = sorted("viewplan_msgs/msg/" + name for name in os.listdir(os.path.join(idl_root, "viewplan_msgs", "msg")))
    files = viewplan_idlgen.load(idl_root, rels)
    viewplan_idlgen.resolve_types(files)
    stale = []
    for idl_file in files:
        if not idl_file.rel.startswith("viewplan_msgs/"):
            continue
        name = os.path.basename(idl_file.rel)[: -len(".idl")]
        text = render(idl_file, os.path.join(idl_root, idl_file.rel))
        target = os.path.join(out_dir, name + ".msg")
        current = open(target).read() if os.path.exists(target) else None
        if current != text:
            stale.append(target)
            if not check:
                os.makedirs(out_dir, exist_ok=True)
                with open(target, "w") as file:
                    file.write(text)
    if check and stale:
        print("out of date (run tools/ros2/idl_to_msg.py):", *stale, sep="\n  ")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
