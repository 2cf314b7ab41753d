#!/usr/bin/env python3
"""The IDL generator accepts the project's subset and rejects the rest with file:line.

Usage: idlgen_test.py PATH/TO/viewplan_idlgen.py
"""
import os
import subprocess
import sys
import tempfile

GENERATOR = sys.argv[1]

GOOD = """
#ifndef GOOD_IDL
#define GOOD_IDL
module pkg { module msg {
module Thing_Constants { const octet RED = 1; };
module dds_ {
@final struct Part_ { unsigned long long id; double values[3]; };
@final struct Thing_ {
  sequence<pkg::msg::dds_::Part_> parts;
  sequence<double, 4> bounded;
  string name;
  string<8> tag;
  @default(value=1.0) double w;
};
//@dds_type_name other::msg::dds_::Thing_
@final struct Renamed_ { octet data[24]; };
}; }; };
#endif
"""

BAD = {
    "typedef": ("module m { typedef double d3[3]; };", "not supported"),
    "keyed": ("module m { @final struct S_ { @key long id; }; };", "key-less"),
    "not final": ("module m { struct S_ { long id; }; };", "@final"),
    "unknown type": ("module m { @final struct S_ { Missing_ x; }; };", "unknown type"),
    "nested sequence": ("module m { @final struct S_ { sequence<sequence<long>> x; }; };", "sequences of sequences"),
    "2d array": ("module m { @final struct S_ { double x[3][3]; }; };", "multi-dimensional"),
    "pragma": ("#pragma keylist S_ id\nmodule m { };", "only include guards"),
    "union": ("module m { union U switch (long) { case 1: long a; }; };", "not supported"),
    "bounded string array": ("module m { @final struct S_ { string<4> x[2]; }; };", "arrays of bounded strings"),
    "bounded string sequence": ("module m { @final struct S_ { sequence<string<4>> x; }; };",
                                "sequences of bounded strings"),
    "misplaced rename": ("module m {\n//@dds_type_name a::B_\nconst long X = 1; };", "right before a struct"),
}


def run(text):
    with tempfile.TemporaryDirectory() as folder:
        with open(os.path.join(folder, "t.idl"), "w", encoding="utf-8") as handle:
            handle.write(text)
        result = subprocess.run(
            [sys.executable, GENERATOR, "--idl-root", folder, "--plain-out", os.path.join(folder, "out"),
             "--cyclonedds-out", os.path.join(folder, "c.cpp"), "--fastdds-out", os.path.join(folder, "f.cpp"),
             "t.idl"],
            capture_output=True, text=True, check=False)
        outputs = [os.path.join(folder, "out", "viewplan", "wire", "t.hpp"), os.path.join(folder, "c.cpp"),
                   os.path.join(folder, "f.cpp"), os.path.join(folder, "out", "viewplan", "wire", "ros_types.hpp")]
        return result, "".join(open(path, encoding="utf-8").read() for path in outputs if os.path.exists(path))


failures = []
result, header = run(GOOD)
if result.returncode != 0:
    failures.append(f"good IDL rejected: {result.stderr}")
for expected in ("struct Thing {", "std::vector<::viewplan::wire::pkg::msg::Part> parts{};",
                 "std::array<double, 3> values{};", "double w{1.0};", "RED = 1;",
                 'kDdsTypeName = "pkg::msg::dds_::Thing_"', "::viewplan::wire::BoundedString<8> tag{};",
                 # a bounded string is checked, then copied into idlc's char array / Fast DDS's fixed_string
                 'CheckBound(in.tag.size(), 8, "tag");', "CopyToChars(in.tag, out.tag);",
                 "out.tag = in.tag().to_string();",
                 # the renamed struct keeps its IDL name as the key, registers under the other
                 'kDdsTypeName = "pkg::msg::dds_::Renamed_"',
                 'RenamedDescriptor(pkg_msg_dds__Renamed__desc, "other::msg::dds_::Thing_")',
                 '{::viewplan::wire::pkg::msg::Renamed::kDdsTypeName, "other::msg::dds_::Thing_",'):
    if expected not in header:
        failures.append(f"generated header lacks: {expected}")
if '"pkg::msg::dds_::Renamed_", "pkg/msg/Renamed"' in header:
    failures.append("a renamed struct (another layout of a ROS 2 type) got a ROS 2 type hash")
for name, (text, message) in BAD.items():
    result, _ = run(text)
    if result.returncode != 2 or "t.idl:" not in result.stderr or message not in result.stderr:
        failures.append(f"{name}: expected exit 2 with 't.idl:' and '{message}', got {result.returncode}: {result.stderr.strip()}")

for failure in failures:
    print("FAIL:", failure)
print(f"{1 + len(BAD) - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
