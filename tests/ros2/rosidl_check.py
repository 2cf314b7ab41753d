#!/usr/bin/python3
"""ROS 2's own IDL tooling on the project's interface package (Debian 12's python3-rosidl
and rosidl-generator-c-cpp 3.3.1, Humble era), instead of only the project's parser:

1. rosidl_adapter translates every ros2/viewplan_msgs/msg/*.msg to IDL, as a ROS 2 build
   does, and rosidl_parser reads the result; every message's fields (names, order, types,
   array sizes, bounds) and constants must equal those of idl/viewplan_msgs/, as the
   project's generator (cmake/viewplan_idlgen.py) reads them.
2. rosidl_generator_c (`rosidl generate -t c`, no ament needed) writes the C types of the
   package and of the upstream messages it uses (ROS2_INTERFACES), gcc compiles them with a
   program that initializes, copies, compares and finalizes one message of each type and a
   sequence of three, linked with Debian's librosidl_runtime_c and librcutils, and runs it.

    rosidl_check.py TOP ROS2_INTERFACES

Run by Debian's python3 (/usr/bin/python3), where python3-rosidl is installed.
"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

from rosidl_parser import definition
from rosidl_parser.parser import parse_idl_file

# idl/'s primitive spellings as rosidl names the .msg types they stand for (idl/ writes
# .msg's uint8 as octet: tools/ros2/idl_to_msg.py writes it back as uint8).
PROJECT_TO_ROSIDL = {
    "boolean": "boolean", "octet": "uint8", "char": "char", "short": "int16",
    "unsigned short": "uint16", "long": "int32", "unsigned long": "uint32", "long long": "int64",
    "unsigned long long": "uint64", "float": "float", "double": "double",
}
UPSTREAM_USED = ["builtin_interfaces/Time", "std_msgs/Header", "geometry_msgs/Point",
                 "geometry_msgs/Quaternion", "geometry_msgs/Pose", "geometry_msgs/Vector3"]


def rosidl_type(value):
    """A rosidl_parser type as text: uint32, std_msgs/msg/Header, double[3], int32[<=4], ..."""
    if isinstance(value, definition.Array):
        return f"{rosidl_type(value.value_type)}[{value.size}]"
    if isinstance(value, definition.BoundedSequence):
        return f"{rosidl_type(value.value_type)}[<={value.maximum_size}]"
    if isinstance(value, definition.UnboundedSequence):
        return f"{rosidl_type(value.value_type)}[]"
    if isinstance(value, definition.BoundedString):
        return f"string<={value.maximum_size}"
    if isinstance(value, definition.UnboundedString):
        return "string"
    if isinstance(value, definition.NamespacedType):
        return "/".join(value.namespaces + [value.name])
    return value.typename


def project_type(ref, array, ros_type_name):
    """The same text for a field of idl/, as viewplan_idlgen parsed it."""
    if ref.kind == "sequence":
        element = project_type(ref.element, 0, ros_type_name)
        return f"{element}[<={ref.bound}]" if ref.bound else f"{element}[]"
    if ref.kind == "primitive":
        text = PROJECT_TO_ROSIDL[ref.name]
    elif ref.kind == "string":
        text = f"string<={ref.bound}" if ref.bound else "string"
    else:
        text = ros_type_name(ref.name)
    return f"{text}[{array}]" if array else text


def number(text):
    return float(str(text).rstrip("uUlL")) if re.fullmatch(r"-?[0-9.eE+\-]+[uUlL]*", str(text)) else text


def rosidl_messages(top, scratch):
    """{name: (fields, constants)} of the package as rosidl's adapter and parser see it."""
    package = top / "ros2" / "viewplan_msgs"
    msgs = sorted(p.name for p in (package / "msg").glob("*.msg"))
    out = scratch / "translated"
    subprocess.run(["rosidl", "translate", "--to", "idl", "-o", str(out), "viewplan_msgs"]
                   + [f"msg/{m}" for m in msgs], cwd=package, check=True, capture_output=True)
    messages = {}
    for msg in msgs:
        idl = parse_idl_file(definition.IdlLocator(out, pathlib.Path("msg") / (msg[:-4] + ".idl")))
        for element in idl.content.get_elements_of_type(definition.Message):
            name = element.structure.namespaced_type.name
            fields = [(m.name, rosidl_type(m.type)) for m in element.structure.members]
            constants = {c.name: (rosidl_type(c.type), number(c.value)) for c in element.constants}
            messages[name] = (fields, constants)
    return messages


def project_messages(top):
    """The same of idl/viewplan_msgs/, read by the project's own parser."""
    sys.path.insert(0, str(top / "cmake"))
    import viewplan_idlgen
    import viewplan_typehash
    root = top / "idl"
    rels = sorted(f"viewplan_msgs/msg/{p.name}" for p in (root / "viewplan_msgs" / "msg").glob("*.idl"))
    files = viewplan_idlgen.load(str(root), rels)
    viewplan_idlgen.resolve_types(files)
    messages = {}
    for idl_file in files:
        if not idl_file.rel.startswith("viewplan_msgs/"):
            continue
        for struct in idl_file.structs:
            name = struct.name.rstrip("_")
            fields = [(f.name, project_type(f.type, f.array, viewplan_typehash.ros_type_name))
                      for f in struct.fields]
            constants = {c.name: (PROJECT_TO_ROSIDL[c.type], number(c.value))
                         for c in idl_file.consts if c.scope[-1] == f"{name}_Constants"}
            messages[name] = (fields, constants)
    return messages


def compare(theirs, ours):
    problems = []
    for name in sorted(set(theirs) | set(ours)):
        if name not in theirs or name not in ours:
            problems.append(f"{name}: only in {'idl/' if name in ours else 'the .msg package'}")
            continue
        for what, a, b in (("fields", theirs[name][0], ours[name][0]),
                           ("constants", theirs[name][1], ours[name][1])):
            if a != b:
                problems.append(f"{name} {what}: rosidl {a}\n    idl/   {b}")
    return problems


def generate_c(top, upstream, scratch):
    """rosidl_generator_c's C for the package and the upstream messages it uses."""
    out = scratch / "c"
    jobs = {"viewplan_msgs": (top / "ros2" / "viewplan_msgs",
                              sorted(f"msg/{p.name}" for p in (top / "ros2" / "viewplan_msgs" / "msg").glob("*.msg")))}
    for used in UPSTREAM_USED:
        package, name = used.split("/")
        jobs.setdefault(package, (upstream / package, []))[1].append(f"msg/{name}.msg")
    for package, (folder, files) in jobs.items():
        subprocess.run(["rosidl", "generate", "-t", "c", "-o", str(out / package), package] + files,
                       cwd=folder, check=True, capture_output=True)
    return out, sorted(p.name[:-4] for p in (top / "ros2" / "viewplan_msgs" / "msg").glob("*.msg"))


def snake(name):
    return re.sub(r"(?<=[a-z0-9])([A-Z])", r"_\1", name).lower()


def exercise_program(names):
    lines = ["#include <stdio.h>", "#include <string.h>"]
    lines += [f'#include "viewplan_msgs/msg/{snake(n)}.h"' for n in names]
    lines += ["int main(void) {", "  int failures = 0;"]
    for n in names:
        t = f"viewplan_msgs__msg__{n}"
        lines += [
            "  {",
            f"    {t} a, b;",
            f"    if (!{t}__init(&a) || !{t}__init(&b)) {{ puts(\"{n}: init failed\"); ++failures; }}",
            f"    else if (!{t}__copy(&a, &b) || !{t}__are_equal(&a, &b)) {{ puts(\"{n}: copy differs\"); ++failures; }}",
            f"    else printf(\"{n}: ok (%zu bytes)\\n\", sizeof a);",
            f"    {t}__fini(&a);",
            f"    {t}__fini(&b);",
            f"    {t}__Sequence* s = {t}__Sequence__create(3);",
            f"    if (s == NULL || s->size != 3) {{ puts(\"{n}: sequence failed\"); ++failures; }}",
            f"    {t}__Sequence__destroy(s);",
            "  }",
        ]
    lines += ["  return failures == 0 ? 0 : 1;", "}", ""]
    return "\n".join(lines)


def compile_and_run(out, names, scratch):
    # The generated code includes "<package>/msg/...": one folder above the packages' output.
    include_root = scratch / "include"
    include_root.mkdir()
    for package in os.listdir(out):
        (include_root / package).symlink_to(out / package)
    program = scratch / "exercise.c"
    program.write_text(exercise_program(names))
    binary = scratch / "exercise"
    command = (["gcc", "-std=c11", "-Wall", "-Werror", "-o", str(binary), str(program)]
               + [str(p) for p in out.rglob("*.c")]
               + [f"-I{include_root}", "-I/usr/include/rosidl_runtime_c", "-I/usr/include/rcutils",
                  "-I/usr/include/rosidl_typesupport_interface", "-lrosidl_runtime_c", "-lrcutils"])
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        return [f"gcc failed on rosidl_generator_c's code:\n{result.stderr[-3000:]}"], ""
    run = subprocess.run([str(binary)], capture_output=True, text=True)
    problems = [] if run.returncode == 0 else [f"the program failed:\n{run.stdout}{run.stderr}"]
    return problems, run.stdout


def main(argv):
    top, upstream = pathlib.Path(argv[1]).resolve(), pathlib.Path(argv[2]).resolve()
    with tempfile.TemporaryDirectory() as folder:
        scratch = pathlib.Path(folder)
        theirs = rosidl_messages(top, scratch)
        problems = compare(theirs, project_messages(top))
        print(f"1. {len(theirs)} messages read by rosidl_adapter + rosidl_parser, compared with idl/")
        out, names = generate_c(top, upstream, scratch)
        c_problems, output = compile_and_run(out, names, scratch)
        problems += c_problems
        print(f"2. rosidl_generator_c: {len(list(out.rglob('*.c')))} C files compiled; the program says:")
        print("   " + output.strip().replace("\n", "\n   "))
    for problem in problems:
        print("FAIL", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
