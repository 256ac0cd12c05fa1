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
  sign allowed, digits must follow, a partial read is accepted.
Any other type is the application's: its own converter judges it (kind None).

The validator (check/types.py) and the executor (sim/executor.py) both read this module.
"""
from __future__ import annotations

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
}.items():
    for _n in _names:
        TYPE_KINDS[_n] = _kind

#: one C++ spelling per kind (what the executor records as an entry's type)
CANONICAL = {
    "int8": "int8_t", "int16": "int16_t", "int32": "int", "int64": "long", "uint8": "uint8_t", "uint16": "uint16_t",
    "uint32": "unsigned int", "uint64": "unsigned long", "double": "double", "float": "float", "bool": "bool",
    "string": "std::string", "status": "NodeStatus", "stoul": "std::chrono::milliseconds",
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
    return TYPE_KINDS.get(t)


def canonical(type_name: str | None) -> str | None:
    """One name per C++ type (int32_t and int are one); None for a generic port (BT::Any, no type)."""
    k = kind(type_name)
    if k == "any":
        return None
    if k is None:
        t = type_name.strip()
        return (t[6:] if t.startswith("const ") else t).replace(" ", "")
    return CANONICAL[k]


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
    if kind_ == "stoul":
        m = _STOUL.match(text)
        if m is None:
            raise ConversionError(f"Can't convert string [{text}] to an unsigned number (std::stoul)")
        return Conversion(int(m.group().strip()) % 2**64, text[m.end():])
    return Conversion(text)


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
