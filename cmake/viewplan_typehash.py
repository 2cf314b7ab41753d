"""ROS 2 type hashes of idl/'s structs: REP 2011's RIHS01, as rosidl computes it.

ROS 2 Iron and later put `typehash=RIHS01_<64 hex>;` in every endpoint's USER_DATA and
compare it with their own; Jazzy logs a parse failure for an endpoint without one. The
hash is the SHA-256 of a canonical JSON text of the type's description and of every type
it uses (rosidl_generator_type_description):

    {"type_description": T, "referenced_type_descriptions": [U, ...]}

T and each U (sorted by type name) are {"type_name": "pkg/msg/Name", "fields": [F, ...]},
each F {"name": ..., "type": {"type_id": N, "capacity": N, "string_capacity": N,
"nested_type_name": "pkg/msg/Name" or ""}} in IDL order; no default values, no constants;
keys in that order, separators ", " and ": ", ASCII. type_id is type_description_interfaces'
FieldType: the element's id, plus 48 for an array (capacity: its size), 96 for a bounded
sequence (capacity: its bound) or 144 for an unbounded one.

idl/ spells .msg's uint8 as `octet` (tools/ros2/idl_to_msg.py writes it back as uint8), so
`octet` hashes as UINT8, which is what ROS 2 hashes for the upstream definitions that
idl/ follows. Checked against hashes ROS 2 publishes (tests/idl/type_hash_test.py) and
against an independent computation from the upstream .msg files.
"""
import hashlib
import json

# type_description_interfaces/msg/FieldType.msg, for the IDL primitives idl/ uses.
FIELD_TYPE_IDS = {
    "octet": 3,  # .msg uint8 (see above)
    "short": 4,
    "unsigned short": 5,
    "long": 6,
    "unsigned long": 7,
    "long long": 8,
    "unsigned long long": 9,
    "float": 10,
    "double": 11,
    "boolean": 15,
    "string": 17,
    "bounded_string": 21,  # string<N>, with string_capacity N
    "struct": 1,  # FIELD_TYPE_NESTED_TYPE
}
ARRAY_OFFSET = 48
BOUNDED_SEQUENCE_OFFSET = 96
UNBOUNDED_SEQUENCE_OFFSET = 144


class TypeHashError(Exception):
    pass


def ros_type_name(idl_scoped):
    """geometry_msgs::msg::dds_::Point_ -> geometry_msgs/msg/Point."""
    parts = [part for part in idl_scoped.split("::") if part != "dds_"]
    return "/".join(parts[:-1] + [parts[-1].rstrip("_")])


def field_type(fld, where):
    ref, capacity, offset = fld.type, 0, 0
    if fld.array:
        capacity, offset = fld.array, ARRAY_OFFSET
    if ref.kind == "sequence":
        if fld.array:
            raise TypeHashError(f"{where}: an array of sequences has no ROS 2 field type")
        # A bounded sequence's capacity is its bound, as rosidl's has_maximum_size() gives
        # it; one version of rosidl read here gives 0 instead. idl/ has no bounded sequence.
        capacity = ref.bound
        offset = BOUNDED_SEQUENCE_OFFSET if ref.bound else UNBOUNDED_SEQUENCE_OFFSET
        ref = ref.element
    key = ref.name if ref.kind == "primitive" else ref.kind
    if ref.kind == "string" and ref.bound:
        key = "bounded_string"
    if key not in FIELD_TYPE_IDS:
        raise TypeHashError(f"{where}: no ROS 2 field type for IDL '{key}'")
    return {
        "type_id": FIELD_TYPE_IDS[key] + offset,
        "capacity": capacity,
        "string_capacity": ref.bound if ref.kind == "string" else 0,
        "nested_type_name": ros_type_name(ref.name) if ref.kind == "struct" else "",
    }


def individual_description(struct):
    if not struct.fields:  # rosidl would hash a dummy member; idl/ has no empty struct
        raise TypeHashError(f"{struct.source}: {struct.name} has no field")
    return {
        "type_name": ros_type_name(struct.idl_name),
        "fields": [
            {"name": fld.name, "type": field_type(fld, f"{struct.source}: {struct.name}.{fld.name}")}
            for fld in struct.fields
        ],
    }


def type_hash(struct, structs):
    """RIHS01_<hex> of `struct`; `structs`: every struct by IDL scoped name."""
    referenced, pending = {}, [struct]
    while pending:
        for fld in pending.pop().fields:
            ref = fld.type.element if fld.type.kind == "sequence" else fld.type
            if ref.kind == "struct" and ref.name not in referenced:
                referenced[ref.name] = structs[ref.name]
                pending.append(structs[ref.name])
    descriptions = sorted((individual_description(s) for s in referenced.values()),
                          key=lambda description: description["type_name"])
    text = json.dumps(
        {"type_description": individual_description(struct), "referenced_type_descriptions": descriptions},
        ensure_ascii=True,
        allow_nan=False,
        separators=(", ", ": "),
    )
    return "RIHS01_" + hashlib.sha256(text.encode("utf-8")).hexdigest()
