#!/usr/bin/env python3
"""The ROS 2 interface package (ros2/viewplan_msgs/msg/*.msg) and idl/ agree field for field.

    interface_package_test.py TOP

Parses both sides independently: the .msg files as rosidl reads them (msg_to_idl.py's
parser), the IDL with the project's generator's parser. For every viewplan_msgs type:
the same fields in the same order, with the same type (as rosidl maps .msg types to IDL),
array size or sequence, and the same constants. Also fails if a .msg is missing or extra,
or if tools/ros2/idl_to_msg.py would rewrite one.
"""
import os
import subprocess
import sys


def main(top):
    sys.path.insert(0, os.path.join(top, "cmake"))
    sys.path.insert(0, os.path.join(top, "tests", "ros2"))
    import msg_to_idl
    import viewplan_idlgen

    idl_dir = os.path.join(top, "idl", "viewplan_msgs", "msg")
    msg_dir = os.path.join(top, "ros2", "viewplan_msgs", "msg")
    idl_names = sorted(n[:-4] for n in os.listdir(idl_dir) if n.endswith(".idl"))
    msg_names = sorted(n[:-4] for n in os.listdir(msg_dir) if n.endswith(".msg"))
    problems = []
    if idl_names != msg_names:
        problems.append(f"types differ: idl/ has {idl_names}, ros2/ has {msg_names}")
    files = viewplan_idlgen.load(os.path.join(top, "idl"),
                                 [f"viewplan_msgs/msg/{n}.idl" for n in idl_names])
    viewplan_idlgen.resolve_types(files)
    by_rel = {f.rel: f for f in files}

    def idl_of(ref):
        if ref.kind == "string":
            return "string", False
        if ref.kind == "primitive":
            return ref.name, False
        if ref.kind == "sequence":
            return idl_of(ref.element)[0], True
        return ref.name, False

    for name in sorted(set(idl_names) & set(msg_names)):
        idl_file = by_rel[f"viewplan_msgs/msg/{name}.idl"]
        (struct,) = idl_file.structs
        fields, constants = msg_to_idl.parse(os.path.join(top, "ros2"), "viewplan_msgs", name)
        want = []
        for fld in struct.fields:
            type_name, sequence = idl_of(fld.type)
            want.append((fld.name, type_name, sequence, str(fld.array) if fld.array else ""))
        got = []
        for type_name, is_array, size, field_name in fields:
            got.append((field_name, msg_to_idl.idl_type(type_name), is_array and not size, size or ""))
        if want != got:
            problems.append(f"{name}: fields differ\n    idl/: {want}\n    .msg: {got}")
        want_constants = [(c.type, c.name, c.value) for c in idl_file.consts]
        got_constants = [(msg_to_idl.PRIMITIVES[t], n, v) for t, n, v in constants]
        if want_constants != got_constants:
            problems.append(f"{name}: constants differ: {want_constants} vs {got_constants}")
        print(f"{name}: {len(want)} fields, {len(want_constants)} constants agree"
              if want == got and want_constants == got_constants else f"{name}: DIFFERS")

    check = subprocess.run([sys.executable, os.path.join(top, "tools", "ros2", "idl_to_msg.py"),
                            "--check"], capture_output=True, text=True)
    if check.returncode != 0:
        problems.append(check.stdout.strip())
    for problem in problems:
        print("FAIL", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.getcwd()))
