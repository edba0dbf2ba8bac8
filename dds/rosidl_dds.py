#!/usr/bin/env python3
"""ROS 2 message definitions (.msg) and their DDS IDL, as rosidl lays them out (docs/ros2.md).

  rosidl_dds.py generate PACKAGE MSG_FILE OUT_IDL
      writes the IDL of one .msg file: mrtt's messages (ros2/mrtt_msgs/msg) are their one source,
      the IDL is generated from them at build time.
  rosidl_dds.py check MSG_ROOT IDL_ROOT
      for every MSG_ROOT/<package>/msg/<Type>.msg, checks that IDL_ROOT/<package>/msg/<Type>.idl
      declares <package>::msg::dds_::<Type>_ with the same fields, in the same order, of the same
      types; exit 1 naming the first difference of each file.

The mapping is rosidl's: a message <pkg>/<Type> is the struct <pkg>::msg::dds_::<Type>_ (the
names the RMWs give the DDS types), a fixed array T[N] an IDL array, T[] a sequence; constants go
to a module <Type>_Constants, which has no bearing on the wire. Defaults are not on the wire
either, and are ignored.
"""

import pathlib
import re
import sys

# rosidl primitive type -> IDL type as the ROS 2 RMWs' DDS IDL declares it.
PRIMITIVES = {
    "bool": "boolean", "byte": "octet", "char": "uint8", "uint8": "uint8", "int8": "int8",
    "int16": "int16", "uint16": "uint16", "int32": "int32", "uint32": "uint32",
    "int64": "int64", "uint64": "uint64", "float32": "float", "float64": "double",
    "string": "string",
}
# IDL spellings of the same types, for reading IDL written either way.
IDL_SYNONYMS = {
    "octet": "octet", "uint8": "uint8", "int8": "int8", "boolean": "boolean", "float": "float",
    "double": "double", "string": "string", "short": "int16", "int16": "int16",
    "unsigned short": "uint16", "uint16": "uint16", "long": "int32", "int32": "int32",
    "unsigned long": "uint32", "uint32": "uint32", "long long": "int64", "int64": "int64",
    "unsigned long long": "uint64", "uint64": "uint64",
}
# On the wire uint8 and octet are one byte alike; rosidl writes uint8 and byte as octet.
WIRE_EQUAL = {"uint8": "octet", "char": "octet"}

FIELD = re.compile(r"^(?P<type>[A-Za-z][\w/]*)(?P<array>\[(?P<size>\d*)\])?\s+(?P<name>[a-z]\w*)(?P<rest>.*)$")
CONSTANT = re.compile(r"^(?P<type>\w+)\s+(?P<name>[A-Z][A-Z0-9_]*)\s*=\s*(?P<value>\S+)$")


class DefinitionError(Exception):
    pass


def parse_msg(text, package, where):
    """Fields [(type, size, name)] and constants [(type, name, value)] of a .msg text. A type is
    a primitive or <pkg>/<Type>; size is None (single), -1 (sequence) or N (array)."""
    fields, constants = [], []
    for number, line in enumerate(text.splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        constant = CONSTANT.match(line)
        if constant:
            if constant["type"] not in PRIMITIVES:
                raise DefinitionError(f"{where}:{number}: constant of type {constant['type']}")
            constants.append((constant["type"], constant["name"], constant["value"]))
            continue
        field = FIELD.match(line)
        if not field or "<=" in field["type"]:
            raise DefinitionError(f"{where}:{number}: not a field or constant: {line}")
        kind = field["type"]
        if kind not in PRIMITIVES:
            kind = kind if "/" in kind else f"{package}/{kind}"
            if kind.count("/") != 1:
                raise DefinitionError(f"{where}:{number}: type {field['type']} is not <package>/<Type>")
        size = None if not field["array"] else (-1 if not field["size"] else int(field["size"]))
        fields.append((kind, size, field["name"]))
    return fields, constants


def idl_type(kind):
    if kind in PRIMITIVES:
        return PRIMITIVES[kind]
    package, name = kind.split("/")
    return f"{package}::msg::dds_::{name}_"


def to_idl(package, name, fields, constants, source):
    guard = f"{package}_MSG_{name}_IDL".upper()
    lines = [f"// Generated from {source} by dds/rosidl_dds.py: do not edit.", f"#ifndef {guard}",
             f"#define {guard}"]
    for include in sorted({kind for kind, _, _ in fields if kind not in PRIMITIVES}):
        lines.append(f'#include "{include.replace("/", "/msg/")}.idl"')
    lines.append(f"module {package} {{ module msg {{ module dds_ {{")
    if constants:
        lines.append(f"module {name}_Constants {{")
        lines += [f"  const {PRIMITIVES[kind]} {constant} = {value};" for kind, constant, value in constants]
        lines.append("};")
    lines.append(f"@final struct {name}_ {{")
    for kind, size, field in fields:
        if size is None:
            lines.append(f"  {idl_type(kind)} {field};")
        elif size < 0:
            lines.append(f"  sequence<{idl_type(kind)}> {field};")
        else:
            lines.append(f"  {idl_type(kind)} {field}[{size}];")
    lines += ["};", "}; }; };", "#endif", ""]
    return "\n".join(lines)


IDL_MEMBER = re.compile(r"^(?:sequence<\s*(?P<element>[\w: ]+?)\s*>|(?P<type>[\w: ]+?))\s+(?P<name>\w+)\s*(?:\[(?P<size>\d+)\])?$")


def parse_idl_struct(text, struct, where):
    """The members [(idl type, size, name)] of struct `struct` (its unqualified name) in IDL text."""
    text = re.sub(r"//[^\n]*|/\*.*?\*/", "", text, flags=re.S)
    body = re.search(r"struct\s+" + re.escape(struct) + r"\s*\{(?P<body>[^}]*)\}", text)
    if not body:
        raise DefinitionError(f"{where}: no struct {struct}")
    members = []
    for declaration in filter(None, (d.strip() for d in body["body"].split(";"))):
        declaration = re.sub(r"@\w+(\([^)]*\))?\s*", "", declaration)
        member = IDL_MEMBER.match(declaration)
        if not member:
            raise DefinitionError(f"{where}: cannot read member '{declaration}' of {struct}")
        kind = " ".join((member["element"] or member["type"]).split())
        size = -1 if member["element"] else (int(member["size"]) if member["size"] else None)
        members.append((IDL_SYNONYMS.get(kind, kind), size, member["name"]))
    return members


def wire_type(idl):
    return WIRE_EQUAL.get(idl, idl)


def check(msg_root, idl_root):
    """One line per .msg file whose IDL differs; empty when all agree."""
    problems = []
    msg_files = sorted(pathlib.Path(msg_root).glob("*/msg/*.msg"))
    if not msg_files:
        return [f"{msg_root}: no <package>/msg/<Type>.msg files"]
    for msg in msg_files:
        package, name = msg.parts[-3], msg.stem
        idl = pathlib.Path(idl_root, package, "msg", name + ".idl")
        try:
            fields, _ = parse_msg(msg.read_text(), package, str(msg))
            if not idl.exists():
                raise DefinitionError(f"{idl}: missing")
            members = parse_idl_struct(idl.read_text(), name + "_", str(idl))
            if not re.search(rf"module\s+{package}\s*\{{\s*module\s+msg\s*\{{\s*module\s+dds_\s*\{{",
                             idl.read_text()):
                raise DefinitionError(f"{idl}: {name}_ is not in module {package}::msg::dds_")
            expected = [(wire_type(idl_type(kind)), size, field) for kind, size, field in fields]
            got = [(wire_type(kind), size, field) for kind, size, field in members]
            if len(expected) != len(got):
                raise DefinitionError(f"{idl}: {len(got)} members, {msg} has {len(expected)} fields")
            for index, (want, have) in enumerate(zip(expected, got)):
                if want != have:
                    raise DefinitionError(f"{idl}: member {index} is {have}, {msg} says {want}")
        except DefinitionError as error:
            problems.append(str(error))
    return problems


def main(argv):
    if len(argv) == 5 and argv[1] == "generate":
        package, msg, out = argv[2], pathlib.Path(argv[3]), pathlib.Path(argv[4])
        try:
            fields, constants = parse_msg(msg.read_text(), package, str(msg))
        except DefinitionError as error:
            print(f"rosidl_dds.py: {error}", file=sys.stderr)
            return 2
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(to_idl(package, msg.stem, fields, constants, f"{package}/msg/{msg.name}"))
        return 0
    if len(argv) == 4 and argv[1] == "check":
        problems = check(argv[2], argv[3])
        for problem in problems:
            print(problem, file=sys.stderr)
        if not problems:
            print(f"rosidl_dds.py: every message under {argv[2]} matches its IDL under {argv[3]}")
        return 1 if problems else 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
