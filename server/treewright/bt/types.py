"""Port types and BehaviorTree.CPP 4.10's string conversions: the one table.

A port type name (as a palette or Groot2 writes it) maps to a *kind*; each kind converts a string the
way BT.CPP 4.10's ``convertFromString<T>`` (src/basic_types.cpp) does on Linux:

- integers use ``std::from_chars``: an optional ``-`` (never ``+``, never a leading blank), then
  digits, and the conversion stops at the first other character, so ``"2.5"`` and ``"2abc"`` read as 2
  (``partial``); int8/16/32 and uint8/16/32 go through int64 and a bound check ("Value out of bound"),
  so ``"-1"`` is refused for every unsigned type; a value past 64 bits is refused;
- ``double`` and ``float`` use ``std::from_chars(general)``: ``inf``, ``infinity`` and ``nan`` in any
  case, no ``+``, no blank, no hex; a partial read is accepted; out of range is refused;
- ``bool`` is exactly one of ``1 0 true TRUE True false FALSE False``; ``NodeStatus`` one of
  ``IDLE RUNNING SUCCESS FAILURE SKIPPED``;
- std::string and the generic ports (BT::Any, AnyTypeAllowed, no type) take any text;
- ``chrono::milliseconds`` and its kin are Nav2's conversions (``std::stoul``): leading blanks and a
  sign allowed, digits must follow, a partial read is accepted;
- *composite* kinds (``COMPOSITES``) split the text at ``;`` as BT.CPP's ``splitString`` does (an empty
  text has no field, a last ``;`` ends the text, ``a;;b`` has an empty field) and convert each field
  with the conversions above: BT.CPP's ``std::vector<int|double|bool|std::string>`` (basic_types.cpp,
  ``json:`` + a JSON array also read), and Nav2's message types (nav2_behavior_tree/bt_utils.hpp:
  ``geometry_msgs::msg::Point`` x;y;z, ``Quaternion`` x;y;z;w, ``PoseStamped`` sec;frame;x;y;z;qx;qy;qz;qw,
  vectors of them, ``nav_msgs::msg::Goals`` and ``Path`` (a header sec;frame, then poses),
  ``nav2_msgs::msg::WaypointStatus`` (13 fields) and its vector, ``std::set<int>`` of Nav2 up to Jazzy),
  each with a fixed number of fields (or a multiple of it); a ``json:`` text of a Nav2 type goes to
  Nav2's JSON converters, which Treewright does not judge;
- ``std::shared_ptr<T>`` (kind ``pointer``) has no convertFromString but BT.CPP's generic one, which
  throws ("You didn't implement the template specialization of convertFromString for this type"), so
  every literal but ``json:...`` is refused at load, ``""`` included; SharedQueue<int|bool|double|
  std::string> (``std::shared_ptr<std::deque<T>>``) is the exception, with its own converter.
Any other type is the application's: its own converter judges it (kind None).

The validator (check/types.py) and the executor (sim/engine/) both read this module.
"""
from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from functools import lru_cache

#: kind -> (lowest, highest) for the integer kinds
INT_BOUNDS = {
    "int8": (-(2**7), 2**7 - 1), "int16": (-(2**15), 2**15 - 1), "int32": (-(2**31), 2**31 - 1),
    "int64": (-(2**63), 2**63 - 1),
    "uint8": (0, 2**8 - 1), "uint16": (0, 2**16 - 1), "uint32": (0, 2**32 - 1), "uint64": (0, 2**64 - 1),
}
SIGNED = frozenset(["int8", "int16", "int32", "int64"])
UNSIGNED = frozenset(["uint8", "uint16", "uint32", "uint64"])
INTEGER = SIGNED | UNSIGNED
FLOATING = frozenset(["double", "float"])
NUMERIC = INTEGER | FLOATING


@dataclass(frozen=True)
class Layout:
    """A type whose convertFromString splits its text at ';' and converts each field."""

    label: str  #: the name in the converter's message ("invalid number of fields for point attribute")
    record: tuple[str, ...]  #: the kinds of one record's fields
    header: tuple[str, ...] = ()  #: fields before the records (the header of nav_msgs Goals and Path)
    many: bool = False  #: any number of records (a vector), else exactly one
    json: str | None = None  #: "bt": BT.CPP parses json:[...] itself; "app": the application's JSON converter
    example: str = ""  #: what the validator says the port needs


_POSE = ("int64", "string") + ("double",) * 7  # sec;frame;x;y;z;qx;qy;qz;qw (bt_utils.hpp)
_WAYPOINT = ("uint8", "uint32") + _POSE + ("uint16", "string")  # status;index;pose...;error_code;error_msg
_POSE_EX = "0;map;1.0;2.0;0.0;0.0;0.0;0.0;1.0"
_WAYPOINT_EX = f"0;1;{_POSE_EX};0;none"

#: composite kind -> its layout (Nav2 at navigation2 a3a97043, BT.CPP 4.10)
COMPOSITES: dict[str, Layout] = {
    "vector_int": Layout("std::vector<int>", ("int32",), many=True, json="bt",
                         example="whole numbers separated by ';', such as 1;2;3"),
    "vector_double": Layout("std::vector<double>", ("double",), many=True, json="bt",
                            example="numbers separated by ';', such as 0.5;1.5"),
    "vector_bool": Layout("std::vector<bool>", ("bool",), many=True, json="bt",
                          example="true or false values separated by ';', such as true;false"),
    "vector_string": Layout("std::vector<std::string>", ("string",), many=True, json="bt",
                            example="texts separated by ';', such as a;b"),
    "int_set": Layout("std::set<int>", ("int32",), many=True,
                      example="whole numbers separated by ';', such as 100;204"),
    "point": Layout("point", ("double",) * 3, json="app",
                    example="a point written x;y;z (3 numbers separated by ';', such as 1.0;2.0;0.0)"),
    "quaternion": Layout("orientation", ("double",) * 4, json="app",
                         example="a quaternion written x;y;z;w (4 numbers separated by ';', such as 0.0;0.0;0.0;1.0)"),
    "pose_stamped": Layout("PoseStamped", _POSE, json="app",
                           example="a pose written sec;frame;x;y;z;qx;qy;qz;qw (9 fields separated by ';', "
                                   f"such as {_POSE_EX})"),
    "pose_stamped_vector": Layout("std::vector<PoseStamped>", _POSE, many=True, json="app",
                                  example="poses of 9 fields each (sec;frame;x;y;z;qx;qy;qz;qw), all separated by ';', "
                                          f"such as {_POSE_EX}"),
    "goals": Layout("Goals", _POSE, header=("int64", "string"), many=True, json="app",
                    example="a header sec;frame, then poses of 9 fields each (sec;frame;x;y;z;qx;qy;qz;qw), all "
                            f"separated by ';', such as 0;map;{_POSE_EX}"),
    "path": Layout("Path", _POSE, header=("int64", "string"), many=True, json="app",
                   example="a header sec;frame, then poses of 9 fields each (sec;frame;x;y;z;qx;qy;qz;qw), all "
                           f"separated by ';', such as 0;map;{_POSE_EX}"),
    "waypoint_status": Layout("WaypointStatus", _WAYPOINT, json="app",
                              example="a waypoint status written status;index;sec;frame;x;y;z;qx;qy;qz;qw;error_code;"
                                      f"error_msg (13 fields separated by ';', such as {_WAYPOINT_EX})"),
    "waypoint_status_vector": Layout("std::vector<WaypointStatus>", _WAYPOINT, many=True, json="app",
                                     example="waypoint statuses of 13 fields each (status;index;sec;frame;x;y;z;qx;qy;"
                                             f"qz;qw;error_code;error_msg), all separated by ';', such as {_WAYPOINT_EX}"),
}

#: every port type name Treewright knows -> its kind. Names as C++ (LP64 Linux: long is 64 bits),
#: BT.CPP's demangled names and Groot2's short names write them.
TYPE_KINDS: dict[str, str] = {}
for _kind, _names in {
    "int8": ("int8_t", "std::int8_t", "int8", "signed char"),
    "int16": ("int16_t", "std::int16_t", "int16", "short", "short int", "signed short"),
    "int32": ("int", "int32_t", "std::int32_t", "int32", "signed", "signed int"),
    "int64": ("long", "long int", "int64_t", "std::int64_t", "int64", "long long", "long long int", "signed long"),
    "uint8": ("uint8_t", "std::uint8_t", "uint8", "unsigned char"),
    "uint16": ("uint16_t", "std::uint16_t", "uint16", "unsigned short", "unsigned short int"),
    "uint32": ("unsigned", "unsigned int", "uint32_t", "std::uint32_t", "uint32", "uint"),
    "uint64": ("unsigned long", "unsigned long int", "uint64_t", "std::uint64_t", "uint64", "size_t", "std::size_t",
               "unsigned long long"),
    "double": ("double", "long double"),
    "float": ("float",),
    "bool": ("bool",),
    "string": ("std::string", "string", "str", "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >",
               "std::basic_string<char>"),
    "status": ("NodeStatus", "BT::NodeStatus"),
    "any": ("BT::Any", "Any", "AnyTypeAllowed", "BT::AnyTypeAllowed"),
    "stoul": ("chrono::milliseconds", "std::chrono::milliseconds", "std::chrono::duration<long, std::ratio<1l, 1000l> >",
              "chrono::seconds", "std::chrono::seconds", "std::chrono::duration<long, std::ratio<1l, 1l> >"),
    "vector_int": ("std::vector<int>", "vector<int>"),
    "vector_double": ("std::vector<double>", "vector<double>"),
    "vector_bool": ("std::vector<bool>", "vector<bool>"),
    "vector_string": ("std::vector<std::string>", "vector<std::string>", "vector<string>", "std::vector<string>"),
    "int_set": ("std::set<int>", "set<int>"),
    "point": ("geometry_msgs::msg::Point",),
    "quaternion": ("geometry_msgs::msg::Quaternion",),
    "pose_stamped": ("geometry_msgs::msg::PoseStamped",),
    "pose_stamped_vector": ("std::vector<geometry_msgs::msg::PoseStamped>", "vector<geometry_msgs::msg::PoseStamped>"),
    "goals": ("nav_msgs::msg::Goals",),
    "path": ("nav_msgs::msg::Path",),
    "waypoint_status": ("nav2_msgs::msg::WaypointStatus",),
    "waypoint_status_vector": ("std::vector<nav2_msgs::msg::WaypointStatus>", "vector<nav2_msgs::msg::WaypointStatus>"),
}.items():
    for _n in _names:
        TYPE_KINDS[_n] = _kind

#: one C++ spelling per kind (what the executor records as an entry's type)
CANONICAL = {
    "int8": "int8_t", "int16": "int16_t", "int32": "int", "int64": "long", "uint8": "uint8_t", "uint16": "uint16_t",
    "uint32": "unsigned int", "uint64": "unsigned long", "double": "double", "float": "float", "bool": "bool",
    "string": "std::string", "status": "NodeStatus", "stoul": "std::chrono::milliseconds",
    **{k: next(n for n, kk in TYPE_KINDS.items() if kk == k) for k in COMPOSITES},
}

#: kinds whose ports take any text without conversion
UNTYPED = frozenset(["string", "any"])

EXAMPLES = {
    **{k: "a whole number such as 3" for k in SIGNED},
    **{k: "a whole number, 0 or more, such as 1000" for k in UNSIGNED},
    "double": "a number such as 0.5", "float": "a number such as 0.5",
    "bool": "true or false",
    "status": "one of SUCCESS, FAILURE, RUNNING, SKIPPED",
    "stoul": "a whole number of milliseconds such as 1000",
    **{k: lay.example for k, lay in COMPOSITES.items()},
    "pointer": "a blackboard entry holding the object (BehaviorTree.CPP cannot make a std::shared_ptr from "
               "text; leave the attribute out to use the port's default)",
}

BOOL_TRUE = frozenset(["1", "true", "TRUE", "True"])
BOOL_FALSE = frozenset(["0", "false", "FALSE", "False"])
STATUSES = ("IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED")

_SIGNED_PREFIX = re.compile(r"-?\d+")
_UNSIGNED_PREFIX = re.compile(r"\d+")
# std::from_chars(general) for floating point: sign '-' only, inf/infinity/nan(...), decimal with an
# optional exponent (an exponent without digits is not consumed)
_FLOAT_PREFIX = re.compile(
    r"-?(?:(?P<inf>infinity|inf)|(?P<nan>nan(?:\([0-9A-Za-z_]*\))?)|(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?))",
    re.I,
)
_STOUL = re.compile(r"[ \t\n\v\f\r]*[+-]?\d+")
FLOAT_MAX = 3.4028234663852886e38


@dataclass(frozen=True)
class Conversion:
    """A string BT.CPP converts: its value, and `rest`, the text convertFromString ignored ('' when all)."""

    value: object
    rest: str = ""

    @property
    def partial(self) -> bool:
        return bool(self.rest)


class ConversionError(ValueError):
    """BT.CPP's convertFromString throws: the message is BT.CPP's own."""


@lru_cache(maxsize=4096)
def kind(type_name: str | None) -> str | None:
    """The kind of a port type name; 'any' for no type; None for an application type (or unknown)."""
    if type_name is None:
        return "any"
    t = type_name.strip()
    if t.startswith("const "):
        t = t[6:].strip()
    if not t:
        return "any"
    k = TYPE_KINDS.get(t)
    if k is not None:
        return k
    n = _normalize(t)
    k = _NORMALIZED.get(n)
    if k is None and n.startswith("shared_ptr<") and n not in _SHARED_QUEUES:
        return "pointer"
    return k


def _normalize(t: str) -> str:
    """A C++ type name without blanks, std:: and the allocators and comparators that demangled names
    spell out: 'std::vector<geometry_msgs::msg::PoseStamped_<std::allocator<void> >, std::allocator<...> >'
    and 'vector<geometry_msgs::msg::PoseStamped>' are one name."""
    t = re.sub(r"\s+", "", t).replace("std::", "").replace("__cxx11::", "")
    t = t.replace("basic_string<char,char_traits<char>,allocator<char>>", "string").replace("basic_string<char>", "string")
    t = t.replace("_<allocator<void>>", "")
    prev = None
    while prev != t:
        prev = t
        t = re.sub(r",(?:allocator|less)<[^<>]*>", "", t)
    return t


_NORMALIZED = {_normalize(n): k for n, k in TYPE_KINDS.items()}
#: BT.CPP 4.10's SharedQueue<T> (decorators/loop_node.h): the only std::shared_ptr with a convertFromString
_SHARED_QUEUES = frozenset(f"shared_ptr<deque<{t}>>" for t in ("int", "bool", "double", "string"))


def canonical(type_name: str | None) -> str | None:
    """One name per C++ type (int32_t and int are one); None for a generic port (BT::Any, no type)."""
    k = kind(type_name)
    if k == "any":
        return None
    if k is None or k == "pointer":
        t = type_name.strip()
        return (t[6:] if t.startswith("const ") else t).replace(" ", "")
    return CANONICAL[k]


def application_type(type_name: str | None) -> bool:
    """A type of the application (a class, a pointer to one), not one of BT.CPP's or Nav2's: the ones a
    registered polymorphic cast may connect."""
    return kind(type_name) in (None, "pointer")


def strongly_typed(type_name: str | None) -> bool:
    """BT.CPP's PortInfo::isStronglyTyped: every type but AnyTypeAllowed and BT::Any (and no type)."""
    return kind(type_name) != "any"


def convert(kind_: str | None, text: str) -> Conversion:
    """convertFromString for a kind; raises ConversionError with BT.CPP's message. Kinds without a
    conversion here (None: application types; string; any) return the text itself."""
    if kind_ in INT_BOUNDS:
        m = (_UNSIGNED_PREFIX if kind_ == "uint64" else _SIGNED_PREFIX).match(text)  # uint8..32 go through int64
        if m is None:
            raise ConversionError(f"Can't convert string [{text}] to integer")
        v = int(m.group())
        lo64, hi64 = INT_BOUNDS["uint64" if kind_ == "uint64" else "int64"]
        if not lo64 <= v <= hi64:
            raise ConversionError(f"Can't convert string [{text}] to integer")
        lo, hi = INT_BOUNDS[kind_]
        if not lo <= v <= hi:
            raise ConversionError(f"Value out of bound when converting [{text}] to integer")
        return Conversion(v, text[m.end():])
    if kind_ in FLOATING:
        m = _FLOAT_PREFIX.match(text)
        if m is None:
            raise ConversionError(f"Can't convert string [{text}] to {kind_}")
        neg = text.startswith("-")
        if m.group("inf"):
            v = -math.inf if neg else math.inf
        elif m.group("nan"):
            v = math.nan
        else:
            v = float(m.group())
            limit = FLOAT_MAX if kind_ == "float" else 1.7976931348623157e308
            if math.isinf(v) or abs(v) > limit:
                raise ConversionError(f"Can't convert string [{text}] to {kind_}")
        return Conversion(v, text[m.end():])
    if kind_ == "bool":
        if text in BOOL_TRUE:
            return Conversion(True)
        if text in BOOL_FALSE:
            return Conversion(False)
        raise ConversionError("convertFromString(): invalid bool conversion")
    if kind_ == "status":
        if text in STATUSES:
            return Conversion(text)
        raise ConversionError(f"Cannot convert this to NodeStatus: {text}")
    if kind_ in COMPOSITES:
        return _convert_composite(COMPOSITES[kind_], text)
    if kind_ == "pointer":
        if text.startswith("json:"):  # the generic convertFromString hands it to convertFromJSON
            return Conversion(text)
        # BT.CPP's generic convertFromString<T> (basic_types.h), where no specialization exists
        raise ConversionError("You didn't implement the template specialization of convertFromString for this type")
    if kind_ == "stoul":
        if text.startswith("json:"):  # Nav2's convertFromJSON<std::chrono::milliseconds>
            return Conversion(text)
        m = _STOUL.match(text)
        if m is None:
            raise ConversionError(f"Can't convert string [{text}] to an unsigned number (std::stoul)")
        return Conversion(int(m.group().strip()) % 2**64, text[m.end():])
    return Conversion(text)


def split_string(text: str) -> list[str]:
    """BT.CPP's splitString(text, ';'): no field for an empty text, none after a last ';'."""
    parts = text.split(";")
    return parts[:-1] if parts and parts[-1] == "" else parts


def _reject_constant(name: str):
    raise ValueError(name)


def _convert_composite(lay: Layout, text: str) -> Conversion:
    if text.startswith("json:") and lay.json == "app":
        return Conversion(text)  # the application's convertFromJSON judges it
    if text.startswith("json:") and lay.json == "bt":  # nlohmann::json::parse(...).get<std::vector<T>>()
        try:
            data = json.loads(text[5:], parse_constant=_reject_constant)
        except ValueError:
            raise ConversionError(f"[json.exception.parse_error] {lay.label} cannot be read from {text[5:]!r}") from None
        elem = lay.record[0]
        ok = isinstance(data, list) and all(
            isinstance(v, str) if elem == "string" else isinstance(v, bool) if elem == "bool"
            else isinstance(v, (int, float)) for v in data)
        if not ok:
            raise ConversionError(f"[json.exception.type_error] {text[5:]!r} is not a JSON array for {lay.label}")
        return Conversion(data)
    parts = split_string(text)
    n, width, head = len(parts), len(lay.record), len(lay.header)
    if lay.many:
        good = n >= head and (n - head) % width == 0
        want = (f"{head} header fields and then {width} per record" if head else f"a multiple of {width}") if width > 1 else ""
    else:
        good, want = n == width, f"exactly {width}"
    if not good:
        # Nav2's message (bt_utils.hpp writes it with a stray ')')
        raise ConversionError(f"invalid number of fields for {lay.label} attribute: {n} given, {want} expected")
    kinds = list(lay.header) + list(lay.record) * ((n - head) // width)
    values = []
    for i, (k, part) in enumerate(zip(kinds, parts), 1):
        try:
            values.append(convert(k, part).value)
        except ConversionError as e:  # BT.CPP's message for the field, and which field it is
            raise ConversionError(f"field {i} of {n}: {e}") from None
    return Conversion(values)


def accepts(kind_: str | None, text: str) -> bool:
    """Does BT.CPP convert text to this kind without throwing (a partial read counts)?"""
    try:
        convert(kind_, text)
    except ConversionError:
        return False
    return True


def python_kind(v) -> str | None:
    """The kind a Python value on the blackboard stands for (bool, int64, double, string)."""
    if isinstance(v, bool):
        return "bool"
    if isinstance(v, int):
        return "int64"
    if isinstance(v, float):
        return "double"
    if isinstance(v, str):
        return "string"
    return None


def python_type_name(v) -> str | None:
    """The port type name a Python value put on the blackboard stands for (the executor's entries)."""
    k = python_kind(v)
    return {"int64": "int", "string": "std::string"}.get(k, k) if k else None


# -- port connections (BT.CPP docs/PORT_CONNECTION_RULES.md, xml_parsing.cpp) -------------------------

def connection_conflict(entry_type: str | None, port_type: str | None) -> bool:
    """Does a port of port_type, using an entry that was first created with entry_type, make BT.CPP refuse
    the tree ("The creation of the tree failed because the port [k] was initially created with type
    [A] and, later type [B] was used somewhere else")?

    Rules: a generic port (BT::Any, AnyTypeAllowed, no type) connects to anything; an entry first created
    as std::string is a universal donor (convertFromString reads it for any type); otherwise the
    entry's type is locked by its first strongly typed use, and another type is refused, int and double
    included (BT.CPP does no numeric casts between port types)."""
    if not strongly_typed(entry_type) or not strongly_typed(port_type):
        return False
    a, b = canonical(entry_type), canonical(port_type)
    if a == b:
        return False
    if kind(entry_type) == "string":
        return False
    return True
