#!/usr/bin/env python3
"""Generates viewplan's vendor-neutral message code from the IDL in idl/.

idl/ is the only definition of the wire types. The DDS vendors' own generators (idlc,
fastddsgen) turn it into each vendor's type support; this script turns the same files into

  * plain C++ structs (`viewplan::wire::<pkg>::msg::<Name>`) that service code uses and that
    mention no vendor, with a field visitor (`ForEachField`) for generic code such as tests;
  * for each vendor, the functions that copy a plain struct to the vendor's generated type
    and back, plus a table that the vendor layer looks types up in by their DDS type name;
  * viewplan/wire/ros_types.hpp: each struct's ROS 2 type name and type hash
    (viewplan_typehash.py), for the endpoints' USER_DATA.

It reads a deliberately small subset of IDL 4, the subset the project writes:
`#include "..."`, nested `module`s, `@final struct`s, `const` declarations, fields of the
classic primitive types, `string` and bounded `string<N>` (single fields), nested structs,
one-dimensional arrays and unbounded or bounded `sequence<T>` of a non-sequence type, and
`@default(value=...)` on a field. One extension, in a comment so that idlc and fastddsgen
read past it: a line `//@dds_type_name a::b::C_` right before a struct registers that
struct with the vendors under that DDS type name instead of its own (two layouts of one
ROS 2 type: Humble's and Iron's rmw_dds_common/msg/ParticipantEntitiesInfo). The plain
struct's kDdsTypeName stays its IDL name, which the generated tables are keyed on.
Anything else is an error naming the file and line, so that an IDL change the generator
does not understand never turns into silently wrong code.
"""

import argparse
import os
import re
import sys
from dataclasses import dataclass, field

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewplan_rosmsg  # noqa: E402
import viewplan_typehash  # noqa: E402

PRIMITIVES = {
    # IDL name: C++ type (the same spelling is what idlc and fastddsgen emit)
    "boolean": "bool",
    "octet": "std::uint8_t",
    "char": "char",
    "short": "std::int16_t",
    "unsigned short": "std::uint16_t",
    "long": "std::int32_t",
    "unsigned long": "std::uint32_t",
    "long long": "std::int64_t",
    "unsigned long long": "std::uint64_t",
    "float": "float",
    "double": "double",
}


class IdlError(Exception):
    pass


@dataclass
class TypeRef:
    kind: str  # "primitive", "string", "struct", "sequence"
    name: str = ""  # primitive IDL name, or the struct's full IDL scoped name
    element: "TypeRef" = None  # for sequences
    bound: int = 0  # bounded sequence maximum, 0 = unbounded


@dataclass
class Field:
    name: str
    type: TypeRef
    array: int = 0  # 0 = not an array
    default: str = ""


@dataclass
class Struct:
    scope: list  # IDL modules, e.g. ["geometry_msgs", "msg", "dds_"]
    name: str  # IDL name, e.g. "Point_"
    fields: list
    source: str  # IDL file, relative to the IDL root
    wire_name: str = ""  # the DDS type name on the wire when `//@dds_type_name` renames it

    @property
    def idl_name(self):
        return "::".join(self.scope + [self.name])

    @property
    def dds_type_name(self):
        return self.wire_name or self.idl_name


@dataclass
class Const:
    scope: list
    name: str
    type: str
    value: str


@dataclass
class IdlFile:
    rel: str  # e.g. "geometry_msgs/msg/Point.idl"
    includes: list = field(default_factory=list)
    structs: list = field(default_factory=list)
    consts: list = field(default_factory=list)


TOKEN = re.compile(
    r'\s*(?:(?P<string>"[^"]*")|(?P<number>-?[0-9][0-9.eE+\-]*)|(?P<word>[A-Za-z_][A-Za-z0-9_]*)'
    r"|(?P<scope>::)|(?P<punct>[{}();<>,\[\]=@:]))"
)


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


DDS_TYPE_NAME_DIRECTIVE = re.compile(r"^[ \t]*//@dds_type_name[ \t]+([A-Za-z_][A-Za-z0-9_:]*)[ \t]*$", re.M)


def tokenize(text, path):
    tokens = []
    # The one directive in a comment becomes a line that survives strip_comments().
    text = DDS_TYPE_NAME_DIRECTIVE.sub(r"#dds_type_name \1", text)
    for line_no, line in enumerate(strip_comments(text).split("\n"), start=1):
        stripped = line.strip()
        if stripped.startswith("#dds_type_name "):
            tokens.append(("dds_type_name", stripped.split()[1], line_no))
            continue
        if stripped.startswith("#"):
            # Include guards (idlc's preprocessor has no #pragma once) and includes only.
            if re.fullmatch(r"#(ifndef|define)\s+[A-Z0-9_]+|#endif(\s.*)?", stripped):
                continue
            match = re.fullmatch(r'#include\s+"([^"]+)"', stripped)
            if not match:
                raise IdlError(f"{path}:{line_no}: only include guards and '#include \"file.idl\"' are supported")
            tokens.append(("include", match.group(1), line_no))
            continue
        pos = 0
        while pos < len(line):
            if line[pos:].strip() == "":
                break
            match = TOKEN.match(line, pos)
            if not match:
                raise IdlError(f"{path}:{line_no}: unexpected text '{line[pos:].strip()}'")
            kind = match.lastgroup
            tokens.append((kind, match.group(kind), line_no))
            pos = match.end()
    return tokens


class Parser:
    def __init__(self, rel, text):
        self.rel = rel
        self.tokens = tokenize(text, rel)
        self.pos = 0
        self.result = IdlFile(rel=rel)

    def error(self, message):
        line = self.tokens[min(self.pos, len(self.tokens) - 1)][2] if self.tokens else 1
        raise IdlError(f"{self.rel}:{line}: {message}")

    def peek(self, offset=0):
        index = self.pos + offset
        return self.tokens[index] if index < len(self.tokens) else (None, None, None)

    def take(self, value=None):
        token = self.peek()
        if token[0] is None:
            self.error("unexpected end of file")
        if value is not None and token[1] != value:
            self.error(f"expected '{value}', found '{token[1]}'")
        self.pos += 1
        return token[1]

    def word(self):
        kind, value, _ = self.peek()
        if kind != "word":
            self.error(f"expected a name, found '{value}'")
        self.pos += 1
        return value

    def parse(self):
        while self.peek()[0] == "include":
            self.result.includes.append(self.take())
        self.parse_definitions([])
        if self.peek()[0] is not None:
            self.error(f"unexpected '{self.peek()[1]}'")
        return self.result

    def parse_definitions(self, scope):
        while self.peek()[0] is not None and self.peek()[1] != "}":
            wire_name = self.take() if self.peek()[0] == "dds_type_name" else ""
            annotations = self.parse_annotations()
            if wire_name and self.peek()[1] != "struct":
                self.error("//@dds_type_name must come right before a struct")
            keyword = self.word()
            if keyword == "module":
                if annotations:
                    self.error("annotations on modules are not supported")
                name = self.word()
                self.take("{")
                self.parse_definitions(scope + [name])
                self.take("}")
                self.take(";")
            elif keyword == "struct":
                self.parse_struct(scope, annotations, wire_name)
            elif keyword == "const":
                self.parse_const(scope)
            else:
                self.error(f"'{keyword}' is not supported here (module, struct or const expected)")

    def parse_annotations(self):
        annotations = {}
        while self.peek()[1] == "@":
            self.take("@")
            name = self.word()
            value = ""
            if self.peek()[1] == "(":
                self.take("(")
                parts = []
                while self.peek()[1] != ")":
                    parts.append(self.take())
                self.take(")")
                value = " ".join(parts)
            annotations[name] = value
        return annotations

    def parse_struct(self, scope, annotations, wire_name=""):
        if set(annotations) - {"final"}:
            self.error("structs must be @final (key-less, XCDR1); other annotations are not supported")
        if "final" not in annotations:
            self.error("structs must be declared @final")
        name = self.word()
        self.take("{")
        fields = []
        while self.peek()[1] != "}":
            field_annotations = self.parse_annotations()
            if set(field_annotations) - {"default"}:
                self.error("only @default(value=...) is supported on fields (no @key: types are key-less)")
            field_type = self.parse_type(scope)
            field_name = self.word()
            array = 0
            if field_type.kind == "string" and field_type.bound and self.peek()[1] == "[":
                self.error("arrays of bounded strings are not supported")
            if self.peek()[1] == "[":
                self.take("[")
                array = int(self.take())
                self.take("]")
                if self.peek()[1] == "[":
                    self.error("multi-dimensional arrays are not supported")
            self.take(";")
            default = ""
            if "default" in field_annotations:
                match = re.fullmatch(r"value = (\S+)", field_annotations["default"])
                if not match:
                    self.error("write defaults as @default(value=LITERAL)")
                default = match.group(1)
            fields.append(Field(field_name, field_type, array, default))
        self.take("}")
        self.take(";")
        if not fields:
            self.error(f"struct {name} has no fields")
        self.result.structs.append(Struct(scope, name, fields, self.rel, wire_name))

    def parse_const(self, scope):
        type_name = self.parse_primitive_name()
        if type_name is None:
            self.error("constants must have a primitive type")
        name = self.word()
        self.take("=")
        value = self.take()
        self.take(";")
        self.result.consts.append(Const(scope, name, type_name, value))

    def parse_primitive_name(self):
        """The longest run of up to three words that names a primitive ("unsigned long long")."""
        for length in (3, 2, 1):
            words = [self.peek(i) for i in range(length)]
            if all(kind == "word" for kind, _, _ in words):
                name = " ".join(value for _, value, _ in words)
                if name in PRIMITIVES:
                    self.pos += length
                    return name
        return None

    def parse_type(self, scope):
        primitive = self.parse_primitive_name()
        if primitive:
            return TypeRef("primitive", primitive)
        if self.peek()[1] == "string":
            self.take()
            if self.peek()[1] == "<":
                self.take("<")
                bound = int(self.take())
                self.take(">")
                return TypeRef("string", bound=bound)
            return TypeRef("string")
        if self.peek()[1] == "sequence":
            self.take()
            self.take("<")
            element = self.parse_type(scope)
            if element.kind == "sequence":
                self.error("sequences of sequences are not supported")
            if element.kind == "string" and element.bound:
                self.error("sequences of bounded strings are not supported")
            bound = 0
            if self.peek()[1] == ",":
                self.take(",")
                bound = int(self.take())
            self.take(">")
            return TypeRef("sequence", element=element, bound=bound)
        parts = [self.word()]
        while self.peek()[0] == "scope":
            self.take()
            parts.append(self.word())
        return TypeRef("struct", "::".join(parts))


def load(idl_root, files):
    """Parses every file (and what it includes), in include order."""
    parsed = {}
    order = []

    def visit(rel, chain):
        if rel in parsed:
            return
        if rel in chain:
            raise IdlError(f"include cycle: {' -> '.join(chain + [rel])}")
        path = os.path.join(idl_root, rel)
        if not os.path.isfile(path):
            raise IdlError(f"{chain[-1] if chain else rel}: included file '{rel}' not found under {idl_root}")
        with open(path, encoding="utf-8") as handle:
            result = Parser(rel, handle.read()).parse()
        for include in result.includes:
            visit(include, chain + [rel])
        parsed[rel] = result
        order.append(result)

    for rel in files:
        visit(rel, [])
    return order


def resolve_types(idl_files):
    """Makes every struct reference a full scoped name, and checks it exists."""
    structs = {s.idl_name: s for f in idl_files for s in f.structs}
    for idl_file in idl_files:
        for struct in idl_file.structs:
            for fld in struct.fields:
                ref = fld.type.element if fld.type.kind == "sequence" else fld.type
                if ref.kind != "struct":
                    continue
                candidates = [ref.name] + [
                    "::".join(struct.scope[:depth] + [ref.name]) for depth in range(len(struct.scope), 0, -1)
                ]
                for candidate in candidates:
                    if candidate in structs:
                        ref.name = candidate
                        break
                else:
                    raise IdlError(f"{struct.source}: {struct.name}.{fld.name}: unknown type '{ref.name}'")
    return structs


# ----------------------------------------------------------------------------- naming


def plain_scope(scope):
    return ["viewplan", "wire"] + [s for s in scope if s != "dds_"]


def plain_name(idl_scoped):
    parts = idl_scoped.split("::")
    name = parts[-1][:-1] if parts[-1].endswith("_") else parts[-1]
    return "::" + "::".join(plain_scope(parts[:-1]) + [name])


def cyclone_name(idl_scoped):
    return idl_scoped.replace("::", "_")


def header_for(rel):
    return "viewplan/wire/" + rel[: -len(".idl")] + ".hpp"


def cxx_type(ref):
    if ref.kind == "primitive":
        return PRIMITIVES[ref.name]
    if ref.kind == "string":
        return f"::viewplan::wire::BoundedString<{ref.bound}>" if ref.bound else "std::string"
    if ref.kind == "struct":
        return plain_name(ref.name)
    return f"std::vector<{cxx_type(ref.element)}>"


def field_type(fld):
    base = cxx_type(fld.type)
    return f"std::array<{base}, {fld.array}>" if fld.array else base


GENERATED = "// Generated by cmake/viewplan_idlgen.py from {source}. Do not edit.\n"

# ----------------------------------------------------------------------------- plain C++


def write_plain_header(idl_file, out_dir):
    lines = [GENERATED.format(source="idl/" + idl_file.rel), "#pragma once", ""]
    for system in ("array", "cstdint", "string", "vector"):
        lines.append(f"#include <{system}>")
    if any(fld.type.kind == "string" and fld.type.bound for s in idl_file.structs for fld in s.fields):
        lines.append(f'#include "{BOUNDED_STRING_HEADER}"')
    for include in idl_file.includes:
        lines.append(f'#include "{header_for(include)}"')
    lines.append("")
    namespaces = []  # constants grouped by namespace, in file order
    for const in idl_file.consts:
        namespace = "::".join(plain_scope(const.scope))
        if namespace not in namespaces:
            namespaces.append(namespace)
    for namespace in namespaces:
        lines.append(f"namespace {namespace} {{")
        for const in idl_file.consts:
            if "::".join(plain_scope(const.scope)) == namespace:
                lines.append(f"inline constexpr {PRIMITIVES[const.type]} {const.name} = {const.value};")
        lines.append(f"}}  // namespace {namespace}")
        lines.append("")
    for struct in idl_file.structs:
        namespace = "::".join(plain_scope(struct.scope))
        name = plain_name(struct.idl_name).split("::")[-1]
        lines.append(f"namespace {namespace} {{")
        lines.append(f"/// Wire type `{struct.idl_name}` (idl/{struct.source}).")
        lines.append(f"struct {name} {{")
        lines.append(f'  static constexpr const char* kDdsTypeName = "{struct.idl_name}";')
        if struct.wire_name:
            lines.append("  /// The DDS type name on the wire (`//@dds_type_name` in the IDL).")
        lines.append(f'  static constexpr const char* kWireTypeName = "{struct.dds_type_name}";')
        for fld in struct.fields:
            init = f"{{{fld.default}}}" if fld.default else "{}"
            lines.append(f"  {field_type(fld)} {fld.name}{init};")
        lines.append(f"  bool operator==(const {name}&) const = default;")
        lines.append("};")
        lines.append("")
        lines.append("/// Calls visit(\"field\", value) for each field, in IDL order.")
        for constness in ("const ", ""):
            lines.append("template <class Visitor>")
            lines.append(f"void ForEachField({constness}{name}& message, Visitor&& visit) {{")
            for fld in struct.fields:
                lines.append(f'  visit("{fld.name}", message.{fld.name});')
            lines.append("}")
        lines.append(f"}}  // namespace {namespace}")
        lines.append("")
    path = os.path.join(out_dir, header_for(idl_file.rel))
    write_if_changed(path, "\n".join(lines) + "\n")


BOUNDED_STRING_HEADER = "viewplan/wire/bounded_string.hpp"
BOUNDED_STRING = """#pragma once

#include <cstddef>
#include <string>

namespace viewplan::wire {

/// An IDL `string<N>`: a std::string that the vendor conversions refuse above N bytes
/// (TransportError). kBound tells generic code (tests' samples) the bound.
template <std::size_t N>
struct BoundedString : std::string {
  static constexpr std::size_t kBound = N;
  using std::string::string;
  using std::string::operator=;
  BoundedString() = default;
  BoundedString(const std::string& text) : std::string(text) {}  // NOLINT: as a std::string
};

}  // namespace viewplan::wire
"""


def write_type_list(idl_files, out_path):
    lines = [GENERATED.format(source="idl/"), "#pragma once", ""]
    for idl_file in idl_files:
        lines.append(f'#include "{header_for(idl_file.rel)}"')
    lines.append("")
    lines.append("/// X-macro over every wire type: X(PlainType).")
    lines.append("#define VIEWPLAN_WIRE_FOR_EACH_TYPE(X) \\")
    names = [plain_name(s.idl_name) for f in idl_files for s in f.structs]
    lines.append(" \\\n".join(f"  X({n})" for n in names))
    write_if_changed(out_path, "\n".join(lines) + "\n")


# ----------------------------------------------------------------------------- Cyclone DDS


def field_shape(fld):
    """The one dispatch over field kinds that every conversion emitter uses: (container,
    element) with container "array", "sequence" or "single", and element "primitive",
    "boolean", "string", "bounded_string" (single fields only) or "struct"."""
    ref = fld.type
    if fld.array:
        container, element = "array", ref
    elif ref.kind == "sequence":
        container, element = "sequence", ref.element
    else:
        container, element = "single", ref
    kind = element.kind
    if kind == "primitive" and element.name == "boolean":
        kind = "boolean"
    if kind == "string" and element.bound:
        kind = "bounded_string"
    return container, kind


def emit(rules, fld):
    """The C++ lines of one field: the rule for its shape, from a table of an emitter's rules
    keyed by (container, element), where element "*" stands for any element. A sequence with
    a bound is checked first where the emitter passes `bound_check`."""
    container, kind = field_shape(fld)
    rule = rules.get((container, kind)) or rules[(container, "*")]
    return rule(fld.name, fld)


def bound_check(fld):
    if fld.type.kind in ("sequence", "string") and fld.type.bound:
        return [f'  CheckBound(in.{fld.name}.size(), {fld.type.bound}, "{fld.name}");']
    return []


def with_bound_check(rule):
    return lambda n, fld: bound_check(fld) + rule(n, fld)


def cyclone_buffer(n, convert):
    return [
        "  {",
        f"    auto* buffer = arena.Allocate<std::remove_pointer_t<decltype(out.{n}._buffer)>>(in.{n}.size());",
        f"    for (std::size_t i = 0; i < in.{n}.size(); ++i) {convert}",
        f"    SetSequence(out.{n}, buffer, in.{n}.size());",
        "  }",
    ]


def array_loop(fld, body):
    return [f"  for (std::size_t i = 0; i < {fld.array}; ++i) {body}"]


CYCLONE_TO_VENDOR = {
    ("array", "primitive"): lambda n, f: [f"  std::copy(in.{n}.begin(), in.{n}.end(), out.{n});"],
    ("array", "boolean"): lambda n, f: [f"  std::copy(in.{n}.begin(), in.{n}.end(), out.{n});"],
    ("array", "string"): lambda n, f: array_loop(f, f"out.{n}[i] = BorrowString(in.{n}[i]);"),
    ("array", "struct"): lambda n, f: array_loop(f, f"ToVendor(in.{n}[i], out.{n}[i], arena);"),
    ("single", "primitive"): lambda n, f: [f"  out.{n} = in.{n};"],
    ("single", "boolean"): lambda n, f: [f"  out.{n} = in.{n};"],
    ("single", "string"): lambda n, f: [f"  out.{n} = BorrowString(in.{n});"],
    # idlc makes a bounded string a char array of bound + 1.
    ("single", "bounded_string"): with_bound_check(
        lambda n, f: [f"  CopyToChars(in.{n}, out.{n});"]),
    ("single", "struct"): lambda n, f: [f"  ToVendor(in.{n}, out.{n}, arena);"],
    # A sequence of numbers is lent as it is; booleans (std::vector<bool>), strings and
    # structs are converted into an arena buffer.
    ("sequence", "primitive"): with_bound_check(
        lambda n, f: [f"  BorrowSequence(out.{n}, in.{n}.data(), in.{n}.size());"]),
    ("sequence", "boolean"): with_bound_check(
        lambda n, f: cyclone_buffer(n, f"buffer[i] = in.{n}[i];")),
    ("sequence", "string"): with_bound_check(
        lambda n, f: cyclone_buffer(n, f"buffer[i] = BorrowString(in.{n}[i]);")),
    ("sequence", "struct"): with_bound_check(
        lambda n, f: cyclone_buffer(n, f"ToVendor(in.{n}[i], buffer[i], arena);")),
}


def cyclone_copy_sequence(n, convert):
    return [
        f"  out.{n}.resize(in.{n}._length);",
        f"  for (std::size_t i = 0; i < in.{n}._length; ++i) {convert}",
    ]


CYCLONE_FROM_VENDOR = {
    ("array", "primitive"): lambda n, f: [
        f"  std::copy(std::begin(in.{n}), std::end(in.{n}), out.{n}.begin());"],
    ("array", "boolean"): lambda n, f: [
        f"  std::copy(std::begin(in.{n}), std::end(in.{n}), out.{n}.begin());"],
    ("array", "string"): lambda n, f: array_loop(f, f"out.{n}[i] = CopyString(in.{n}[i]);"),
    ("array", "struct"): lambda n, f: array_loop(f, f"FromVendor(in.{n}[i], out.{n}[i]);"),
    ("single", "primitive"): lambda n, f: [f"  out.{n} = in.{n};"],
    ("single", "boolean"): lambda n, f: [f"  out.{n} = in.{n};"],
    ("single", "string"): lambda n, f: [f"  out.{n} = CopyString(in.{n});"],
    ("single", "bounded_string"): lambda n, f: [f"  out.{n} = CopyString(in.{n});"],
    ("single", "struct"): lambda n, f: [f"  FromVendor(in.{n}, out.{n});"],
    ("sequence", "primitive"): lambda n, f: cyclone_copy_sequence(
        n, f"out.{n}[i] = in.{n}._buffer[i];"),
    ("sequence", "boolean"): lambda n, f: cyclone_copy_sequence(
        n, f"out.{n}[i] = in.{n}._buffer[i];"),
    ("sequence", "string"): lambda n, f: cyclone_copy_sequence(
        n, f"out.{n}[i] = CopyString(in.{n}._buffer[i]);"),
    ("sequence", "struct"): lambda n, f: cyclone_copy_sequence(
        n, f"FromVendor(in.{n}._buffer[i], out.{n}[i]);"),
}


def conversion_functions(structs, vendor_name, arena, to_rules, from_rules):
    """ToVendor and FromVendor of every struct (declared first: they call each other), the
    bodies from an emitter's rules. `arena`: ToVendor takes the Cyclone arena."""
    extra = ", Arena& arena" if arena else ""
    lines = []
    for struct in structs:
        plain, vendor = plain_name(struct.idl_name), vendor_name(struct.idl_name)
        lines.append(f"void ToVendor(const {plain}& in, {vendor}& out{extra});")
        lines.append(f"void FromVendor(const {vendor}& in, {plain}& out);")
    lines.append("")
    for struct in structs:
        plain, vendor = plain_name(struct.idl_name), vendor_name(struct.idl_name)
        lines.append(f"void ToVendor(const {plain}& in, {vendor}& out{extra}) {{")
        if arena:
            lines.append("  static_cast<void>(arena);")
        for fld in struct.fields:
            lines += emit(to_rules, fld)
        lines.append("}")
        lines.append(f"void FromVendor(const {vendor}& in, {plain}& out) {{")
        for fld in struct.fields:
            lines += emit(from_rules, fld)
        lines.append("}")
        lines.append("")
    return lines


def find_type_function(vendor_type, find_name, entries):
    """The registry the transport looks a type up in, by its IDL name (kDdsTypeName)."""
    return ["}  // namespace", "", f"const {vendor_type}* {find_name}(std::string_view idl_name) {{",
            f"  static const {vendor_type} kTypes[] = {{"] + entries + [
        "  };",
        f"  for (const {vendor_type}& type : kTypes) {{",
        "    if (type.idl_name == idl_name) return &type;",
        "  }",
        "  return nullptr;",
        "}",
        "",
    ]


def write_cyclone(idl_files, out_path):
    structs = [s for f in idl_files for s in f.structs]
    lines = [GENERATED.format(source="idl/"), '#include "cyclonedds/type_support.hpp"', ""]
    lines += ["#include <algorithm>", "#include <iterator>", "#include <type_traits>", ""]
    for idl_file in idl_files:
        lines.append(f'#include "{idl_file.rel[:-4]}.h"')
        lines.append(f'#include "{header_for(idl_file.rel)}"')
    lines += ["", "namespace viewplan::transport::cyclonedds {", "namespace {", ""]
    lines += conversion_functions(structs, cyclone_name, True, CYCLONE_TO_VENDOR,
                                  CYCLONE_FROM_VENDOR)
    for struct in structs:  # a renamed type's descriptor: idlc's, under the wire name
        if struct.wire_name:
            c_type = cyclone_name(struct.idl_name)
            lines.append(f'const dds_topic_descriptor_t k{c_type}_renamed = '
                         f'RenamedDescriptor({c_type}_desc, "{struct.wire_name}");')
    entries = []
    for struct in structs:
        plain, c_type = plain_name(struct.idl_name), cyclone_name(struct.idl_name)
        descriptor = f"k{c_type}_renamed" if struct.wire_name else f"{c_type}_desc"
        entries += [
            f'      {{{plain}::kDdsTypeName, "{struct.dds_type_name}", &{descriptor}, sizeof({c_type}),',
            f"       [](const void* p, void* s, Arena& a) {{ ToVendor(*static_cast<const {plain}*>(p), *static_cast<{c_type}*>(s), a); }},",
            f"       [](const void* s, void* p) {{ FromVendor(*static_cast<const {c_type}*>(s), *static_cast<{plain}*>(p)); }}}},",
        ]
    lines += find_type_function("CycloneType", "FindCycloneType", entries)
    lines += [
        "}  // namespace viewplan::transport::cyclonedds",
    ]
    write_if_changed(out_path, "\n".join(lines) + "\n")


# ----------------------------------------------------------------------------- Fast DDS


def fastdds_class(idl_scoped):
    return "::" + idl_scoped


# Fast DDS's generated classes hold std::vector, std::array and std::string: everything
# but structs is assigned whole.
FASTDDS_TO_VENDOR = {
    ("array", "*"): lambda n, f: [f"  out.{n}(in.{n});"],
    ("array", "struct"): lambda n, f: array_loop(f, f"ToVendor(in.{n}[i], out.{n}()[i]);"),
    ("single", "*"): lambda n, f: [f"  out.{n}(in.{n});"],
    # fastddsgen makes a bounded string an eprosima::fastrtps::fixed_string<bound>.
    ("single", "bounded_string"): with_bound_check(lambda n, f: [f"  out.{n}(in.{n});"]),
    ("single", "struct"): lambda n, f: [f"  ToVendor(in.{n}, out.{n}());"],
    ("sequence", "*"): with_bound_check(lambda n, f: [f"  out.{n}(in.{n});"]),
    ("sequence", "struct"): with_bound_check(lambda n, f: [
        f"  out.{n}().resize(in.{n}.size());",
        f"  for (std::size_t i = 0; i < in.{n}.size(); ++i) ToVendor(in.{n}[i], out.{n}()[i]);",
    ]),
}

FASTDDS_FROM_VENDOR = {
    ("array", "*"): lambda n, f: [f"  out.{n} = in.{n}();"],
    ("array", "struct"): lambda n, f: array_loop(f, f"FromVendor(in.{n}()[i], out.{n}[i]);"),
    ("single", "*"): lambda n, f: [f"  out.{n} = in.{n}();"],
    ("single", "bounded_string"): lambda n, f: [f"  out.{n} = in.{n}().to_string();"],
    ("single", "struct"): lambda n, f: [f"  FromVendor(in.{n}(), out.{n});"],
    ("sequence", "*"): lambda n, f: [f"  out.{n} = in.{n}();"],
    ("sequence", "struct"): lambda n, f: [
        f"  out.{n}.resize(in.{n}().size());",
        f"  for (std::size_t i = 0; i < out.{n}.size(); ++i) FromVendor(in.{n}()[i], out.{n}[i]);",
    ],
}


def write_fastdds(idl_files, out_path):
    structs = [s for f in idl_files for s in f.structs]
    lines = [GENERATED.format(source="idl/"), '#include "fastdds/type_support.hpp"', ""]
    for idl_file in idl_files:
        lines.append(f'#include "{idl_file.rel[:-4]}PubSubTypes.h"')
        lines.append(f'#include "{header_for(idl_file.rel)}"')
    lines += ["", "namespace viewplan::transport::fastdds {", "namespace {", ""]
    lines += conversion_functions(structs, fastdds_class, False, FASTDDS_TO_VENDOR,
                                  FASTDDS_FROM_VENDOR)
    entries = []
    for struct in structs:
        plain, vendor = plain_name(struct.idl_name), fastdds_class(struct.idl_name)
        entries += [
            f'      {{{plain}::kDdsTypeName, "{struct.dds_type_name}",',
            f"       []() -> eprosima::fastdds::dds::TopicDataType* {{ return new {vendor}PubSubType(); }},",
            f"       []() -> void* {{ return new {vendor}(); }},",
            f"       [](void* s) {{ delete static_cast<{vendor}*>(s); }},",
            f"       [](const void* p, void* s) {{ ToVendor(*static_cast<const {plain}*>(p), *static_cast<{vendor}*>(s)); }},",
            f"       [](const void* s, void* p) {{ FromVendor(*static_cast<const {vendor}*>(s), *static_cast<{plain}*>(p)); }}}},",
        ]
    lines += find_type_function("FastDdsType", "FindFastDdsType", entries)
    lines += [
        "}  // namespace viewplan::transport::fastdds",
    ]
    write_if_changed(out_path, "\n".join(lines) + "\n")


# ----------------------------------------------------------------------------- main


def write_ros_types(idl_files, structs, out_path):
    """viewplan/wire/ros_types.hpp: each struct's ROS 2 type name and type hash."""
    lines = [GENERATED.format(source="idl/"), "#pragma once", "", "#include <string_view>", ""]
    lines.append("namespace viewplan::wire {")
    lines.append("")
    lines.append("/// A wire type's ROS 2 name, REP 2011 type hash (cmake/viewplan_typehash.py) and")
    lines.append("/// `ros2msg` schema: its .msg text and its dependencies' (cmake/viewplan_rosmsg.py).")
    lines.append("struct RosType {")
    lines.append("  std::string_view dds_type_name, ros_type_name, type_hash, ros2msg;")
    lines.append("};")
    lines.append("")
    lines.append("inline constexpr RosType kRosTypes[] = {")
    for idl_file in idl_files:
        for struct in idl_file.structs:
            if struct.wire_name:  # another layout of a ROS 2 type: Humble's, which has no hash
                continue
            name = struct.idl_name
            hashed = viewplan_typehash.type_hash(struct, structs)
            lines.append(f'    {{"{name}", "{viewplan_typehash.ros_type_name(name)}",')
            schema = viewplan_rosmsg.ros2msg_schema(struct, structs, idl_files)
            lines.append(f'     "{hashed}",')
            lines.append(f'     R"msg({schema})msg"}},')
    lines.append("};")
    lines.append("")
    lines.append("/// The ROS 2 identity of one of these DDS type names; nullptr for another name.")
    lines.append("constexpr const RosType* RosTypeOf(std::string_view dds_type_name) {")
    lines.append("  for (const RosType& type : kRosTypes) {")
    lines.append("    if (type.dds_type_name == dds_type_name) return &type;")
    lines.append("  }")
    lines.append("  return nullptr;")
    lines.append("}")
    lines.append("")
    lines.append("}  // namespace viewplan::wire")
    write_if_changed(out_path, "\n".join(lines) + "\n")


def write_if_changed(path, text):
    """Leaves an unchanged file alone, so that a re-run does not trigger a rebuild."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    if os.path.exists(path):
        with open(path, encoding="utf-8") as handle:
            if handle.read() == text:
                return
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8") as handle:
        handle.write(text)
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--idl-root", required=True, help="folder the IDL file names are relative to")
    parser.add_argument("--plain-out", required=True, help="folder for the plain C++ headers")
    parser.add_argument("--cyclonedds-out", help="C++ file for the Cyclone DDS conversions")
    parser.add_argument("--fastdds-out", help="C++ file for the Fast DDS conversions")
    parser.add_argument("files", nargs="+", help="IDL files, relative to --idl-root")
    args = parser.parse_args()
    try:
        idl_files = load(args.idl_root, args.files)
        structs = resolve_types(idl_files)
        write_if_changed(os.path.join(args.plain_out, BOUNDED_STRING_HEADER),
                         GENERATED.format(source="cmake/viewplan_idlgen.py") + BOUNDED_STRING)
        for idl_file in idl_files:
            write_plain_header(idl_file, args.plain_out)
        write_type_list(idl_files, os.path.join(args.plain_out, "viewplan/wire/all_types.hpp"))
        write_ros_types(idl_files, structs, os.path.join(args.plain_out, "viewplan/wire/ros_types.hpp"))
        if args.cyclonedds_out:
            write_cyclone(idl_files, args.cyclonedds_out)
        if args.fastdds_out:
            write_fastdds(idl_files, args.fastdds_out)
    except (IdlError, viewplan_typehash.TypeHashError) as error:
        print(f"viewplan_idlgen: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
