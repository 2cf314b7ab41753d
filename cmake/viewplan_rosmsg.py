"""ROS 2 .msg text of idl/'s structs, and the `ros2msg` schema of a recording.

rosbag2 stores each topic's type in MCAP as a `ros2msg` schema (rosbag2's
docs/message_definition_encoding.md): the type's .msg text, then that of every type it
uses, each after a line of 80 '=' and a line `MSG: <name>`. Readers (Foxglove,
@foxglove/rosmsg) parse it to decode the CDR bytes, so the fields must be the wire's, in
its order; idl/ follows the upstream definitions field for field. The text is written
from idl/ (not copied from upstream): comments are left out, and a nested type is always
written `pkg/Name`, which .msg allows for every type.

The `MSG:` lines name each type as its fields do, `pkg/Name`. rosbag2's document shows
`MSG: pkg/msg/Name` under fields that say `pkg/Name`, but the reader Foxglove uses
(@foxglove/rosmsg 5.0.5, the npm registry's newest) resolves a qualified field type only
by that exact name, and fails on that pairing ("Expected 1 top level type definition");
`pkg/Name` in both places is what it and .msg agree on (tests/mcap/mcap_check.mjs).
"""

MSG_TYPES = {
    "boolean": "bool", "octet": "uint8", "char": "char", "short": "int16",
    "unsigned short": "uint16", "long": "int32", "unsigned long": "uint32",
    "long long": "int64", "unsigned long long": "uint64", "float": "float32",
    "double": "float64",
}
SEPARATOR = "=" * 80


def package_and_name(idl_scoped):
    """geometry_msgs::msg::dds_::Point_ -> ("geometry_msgs", "Point")."""
    scope = idl_scoped.split("::")
    return scope[0], scope[-1].rstrip("_")


def msg_type(ref, package=None):
    """The .msg spelling of a field's type; a struct of `package` without its package."""
    if ref.kind == "string":
        return f"string<={ref.bound}" if ref.bound else "string"
    if ref.kind == "primitive":
        return MSG_TYPES[ref.name]
    if ref.kind == "sequence":
        return msg_type(ref.element, package) + (f"[<={ref.bound}]" if ref.bound else "[]")
    owner, name = package_and_name(ref.name)
    return name if owner == package else f"{owner}/{name}"


def constants_of(struct, idl_files):
    """The constants of module `<Name>_Constants` beside the struct (rosidl's convention)."""
    module = struct.scope[:2] + [struct.name.rstrip("_") + "_Constants"]
    return [c for f in idl_files for c in f.consts if c.scope == module]


def msg_text(struct, idl_files):
    """The struct as a .msg: its constants, then its fields."""
    lines = [f"{MSG_TYPES[c.type]} {c.name}={c.value}" for c in constants_of(struct, idl_files)]
    for fld in struct.fields:
        type_name = msg_type(fld.type)
        if fld.array:
            type_name += f"[{fld.array}]"
        lines.append(f"{type_name} {fld.name}")
    return "\n".join(lines) + "\n"


def nested(struct):
    for fld in struct.fields:
        ref = fld.type.element if fld.type.kind == "sequence" else fld.type
        if ref.kind == "struct":
            yield ref.name


def ros2msg_schema(struct, structs, idl_files):
    """The struct's .msg text, then each type it uses (depth first, once each)."""
    order, seen = [], {struct.idl_name}

    def visit(current):
        for name in nested(current):
            if name not in seen:
                seen.add(name)
                order.append(name)
                visit(structs[name])

    visit(struct)
    parts = [msg_text(struct, idl_files)]
    for name in order:
        package, type_name = package_and_name(name)
        parts.append(f"{SEPARATOR}\nMSG: {package}/{type_name}\n{msg_text(structs[name], idl_files)}")
    return "".join(parts)
