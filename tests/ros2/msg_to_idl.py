#!/usr/bin/env python3
"""Turns ROS 2 .msg definitions into DDS IDL the way rosidl does, for the ROS 2 listener test.

    msg_to_idl.py MSG_ROOT OUT_DIR pkg/Type [pkg/Type ...]

MSG_ROOT holds <pkg>/msg/<Type>.msg (the build tree's tests/ros2_interfaces, written by
upstream_msgs.py from npm's @foxglove/rosmsg-msgs-common: the upstream
definitions). Each requested type and everything it uses is written to
OUT_DIR/<pkg>/msg/<Type>.idl as `module pkg { module msg { module dds_ { struct Type_ }}}`,
with constants in `module Type_Constants`. This is written from the .msg files alone and
never reads the project's idl/: the listener built from it checks the project's wire
types against ROS 2's own definitions. Prints the written paths, relative to OUT_DIR.
"""
import os
import re
import sys

PRIMITIVES = {
    "bool": "boolean", "byte": "octet", "char": "octet", "uint8": "octet", "int8": "octet",
    "int16": "short", "uint16": "unsigned short", "int32": "long", "uint32": "unsigned long",
    "int64": "long long", "uint64": "unsigned long long", "float32": "float",
    "float64": "double", "string": "string",
}
FIELD = re.compile(r"^([A-Za-z0-9_/]+)(\[(\d*)\])?\s+([a-z][a-z0-9_]*)(\s+.*)?$")
CONSTANT = re.compile(r"^([A-Za-z0-9_]+)\s+([A-Z][A-Z0-9_]*)\s*=\s*(\S+)")


def parse(root, package, name):
    path = os.path.join(root, package, "msg", name + ".msg")
    fields, constants = [], []
    with open(path) as file:
        for number, raw in enumerate(file, 1):
            line = raw.split("#", 1)[0].strip()
            if not line:
                continue
            constant = CONSTANT.match(line)
            if constant:
                constants.append((constant.group(1), constant.group(2), constant.group(3)))
                continue
            field = FIELD.match(line)
            if not field:
                raise SystemExit(f"{path}:{number}: cannot read '{line}'")
            type_name, array, size, field_name = field.group(1), field.group(2), field.group(3), field.group(4)
            if type_name not in PRIMITIVES:
                if "/" not in type_name:
                    type_name = f"{package}/{type_name}"
                if type_name == "Header":
                    type_name = "std_msgs/Header"
            fields.append((type_name, array is not None, size, field_name))
    return fields, constants


def idl_type(type_name):
    if type_name in PRIMITIVES:
        return PRIMITIVES[type_name]
    package, name = type_name.split("/")
    return f"{package}::msg::dds_::{name}_"


def main(argv):
    if len(argv) < 4:
        print(__doc__.strip())
        return 2
    root, out = argv[1], argv[2]
    pending, done, written = list(argv[3:]), set(), []
    while pending:
        full = pending.pop()
        if full in done:
            continue
        done.add(full)
        package, name = full.split("/")
        fields, constants = parse(root, package, name)
        includes, members = [], []
        for type_name, is_array, size, field_name in fields:
            if type_name not in PRIMITIVES:
                pending.append(type_name)
                dep_package, dep_name = type_name.split("/")
                include = f'#include "{dep_package}/msg/{dep_name}.idl"'
                if include not in includes:
                    includes.append(include)
            base = idl_type(type_name)
            if is_array and size:
                members.append(f"  {base} {field_name}[{size}];")
            elif is_array:
                members.append(f"  sequence<{base}> {field_name};")
            else:
                members.append(f"  {base} {field_name};")
        guard = f"ROS2REF_{package.upper()}_{name.upper()}"
        text = [f"// {package}/msg/{name}, from its .msg by tests/ros2/msg_to_idl.py",
                f"#ifndef {guard}", f"#define {guard}"] + includes
        text.append(f"module {package} {{ module msg {{")
        if constants:
            text.append(f"module {name}_Constants {{")
            for type_name, constant, value in constants:
                text.append(f"  const {PRIMITIVES[type_name]} {constant} = {value};")
            text.append("};")
        text += ["module dds_ {", f"@final struct {name}_ {{"] + members
        text += ["};", "}; }; };", f"#endif  // {guard}"]
        relative = os.path.join(package, "msg", name + ".idl")
        os.makedirs(os.path.join(out, package, "msg"), exist_ok=True)
        target = os.path.join(out, relative)
        content = "\n".join(text) + "\n"
        if not os.path.exists(target) or open(target).read() != content:
            with open(target, "w") as file:
                file.write(content)
        written.append(relative)
    print(";".join(sorted(written)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
