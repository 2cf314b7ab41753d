#!/usr/bin/env python3
"""The ROS 2 type hashes the build generates (cmake/viewplan_typehash.py) are ROS 2's.

    type_hash_test.py TOP ROS2_INTERFACES

1. Hashes that ROS 2 itself published, from its generated code (rosidl_generator_c's
   *__description.c of Jazzy and later): those of idl/'s Time, Header, Vector3 and
   Twist, of ros_discovery_info's type and the two it uses (rmw_dds_common: bounded
   strings, char arrays), and of std_msgs/msg/String from a one-line IDL written here.
2. Against ROS2_INTERFACES (the upstream .msg files: tests/ros2/upstream_msgs.py): every
   standard type of idl/ hashes as an independent computation from the upstream .msg
   does. That computation is written here again from REP 2011 on purpose, reading .msg
   types (uint8, float64, ...) instead of idl/'s, so that neither a slip in the
   generator nor a field of idl/ that differs from upstream can pass unseen.
"""
import hashlib
import json
import os
import sys
import tempfile

PUBLISHED = {
    "builtin_interfaces::msg::dds_::Time_":
        "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197",
    "std_msgs::msg::dds_::Header_":
        "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01",
    "geometry_msgs::msg::dds_::Vector3_":
        "RIHS01_cc12fe83e4c02719f1ce8070bfd14aecd40f75a96696a67a2a1f37f7dbb0765d",
    "geometry_msgs::msg::dds_::Twist_":
        "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a",
    "rmw_dds_common::msg::dds_::Gid_":
        "RIHS01_ab6f21cfbb0a6dbb837161e1110c2051a2850ed9f9c53944d7115d9bcebedf71",
    "rmw_dds_common::msg::dds_::NodeEntitiesInfo_":
        "RIHS01_8ffef65ee2d088c63b1e8fcd31e800ba9fc8dbe0ee15ca60d1676de5218087a7",
    "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_":
        "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e",
    # Jazzy's sensor_msgs/msg/Image (its Image__description.c); also checked against the
    # upstream .msg below.
    "sensor_msgs::msg::dds_::Image_":
        "RIHS01_d31d41a9a4c4bc8eae9be757b0beed306564f7526c88ea6a4588fb9582527d47",
}
# Not among the upstream interface .msg files (the project's own, and ROS 2's middleware
# types): checked against the published hashes above only.
NOT_UPSTREAM = ("viewplan_msgs::", "rmw_dds_common::", "rmw_dds_common_humble::")
STRING_IDL = "module std_msgs { module msg { module dds_ { @final struct String_ { string data; }; }; }; };\n"
STRING_HASH = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"

# .msg field types as type_description_interfaces/msg/FieldType numbers them (rosidl reads
# char as uint8 and byte as octet).
MSG_FIELD_TYPES = {
    "int8": 2, "uint8": 3, "char": 3, "int16": 4, "uint16": 5, "int32": 6, "uint32": 7,
    "int64": 8, "uint64": 9, "float32": 10, "float64": 11, "bool": 15, "byte": 16, "string": 17,
}


def upstream_description(root, full_name, msg_to_idl):
    package, name = full_name.split("/")
    fields = []
    for type_name, is_array, size, field_name in msg_to_idl.parse(root, package, name)[0]:
        nested = "" if type_name in MSG_FIELD_TYPES else type_name.replace("/", "/msg/")
        type_id = 1 if nested else MSG_FIELD_TYPES[type_name]
        capacity = int(size) if is_array and size else 0
        if is_array:
            type_id += 48 if size else 144
        fields.append({"name": field_name, "type": {"type_id": type_id, "capacity": capacity,
                                                    "string_capacity": 0, "nested_type_name": nested}})
    return {"type_name": f"{package}/msg/{name}", "fields": fields}


def upstream_hash(root, full_name, msg_to_idl):
    top = upstream_description(root, full_name, msg_to_idl)
    seen, pending = {}, [top]
    while pending:
        for field in pending.pop()["fields"]:
            nested = field["type"]["nested_type_name"]
            if nested and nested not in seen:
                seen[nested] = upstream_description(root, nested.replace("/msg/", "/"), msg_to_idl)
                pending.append(seen[nested])
    text = json.dumps({"type_description": top,
                       "referenced_type_descriptions": [seen[k] for k in sorted(seen)]},
                      separators=(", ", ": "))
    return "RIHS01_" + hashlib.sha256(text.encode()).hexdigest()


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    top = argv[1]
    sys.path.insert(0, os.path.join(top, "cmake"))
    sys.path.insert(0, os.path.join(top, "tests", "ros2"))
    import msg_to_idl
    import viewplan_idlgen
    import viewplan_typehash

    idl_root = os.path.join(top, "idl")
    rels = sorted(os.path.join(pkg, "msg", name) for pkg in os.listdir(idl_root)
                  for name in os.listdir(os.path.join(idl_root, pkg, "msg")))
    structs = viewplan_idlgen.resolve_types(viewplan_idlgen.load(idl_root, rels))
    ours = {name: viewplan_typehash.type_hash(struct, structs) for name, struct in structs.items()}
    problems = [f"{name}: {ours[name]}, ROS 2 published {value}"
                for name, value in PUBLISHED.items() if ours[name] != value]

    with tempfile.TemporaryDirectory() as scratch:
        os.makedirs(os.path.join(scratch, "std_msgs", "msg"))
        with open(os.path.join(scratch, "std_msgs", "msg", "String.idl"), "w") as file:
            file.write(STRING_IDL)
        string = viewplan_idlgen.resolve_types(viewplan_idlgen.load(scratch, ["std_msgs/msg/String.idl"]))
        got = viewplan_typehash.type_hash(string["std_msgs::msg::dds_::String_"], string)
        if got != STRING_HASH:
            problems.append(f"std_msgs/msg/String: {got}, ROS 2 published {STRING_HASH}")

    compared = 0
    for name, struct in structs.items():
        if name.startswith(NOT_UPSTREAM):
            continue
        full = viewplan_typehash.ros_type_name(name).replace("/msg/", "/")
        expected = upstream_hash(argv[2], full, msg_to_idl)
        compared += 1
        if ours[name] != expected:
            problems.append(f"{full}: {ours[name]} from idl/, {expected} from the upstream .msg")
    if compared == 0:
        problems.append(f"no type of idl/ compared with the upstream .msg files in {argv[2]}")
    for problem in problems:
        print("FAIL", problem)
    print(f"{len(PUBLISHED) + 1} published hashes checked, {compared} types compared with upstream")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
