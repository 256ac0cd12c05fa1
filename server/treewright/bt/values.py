"""Values on a blackboard and BT.CPP's conversions to a port's type: ``convert_from_string`` (BT.CPP's
convertFromString<T> for the type names of a palette, over the one type table in treewright.bt.types) and
``convert_value`` (an already typed value to a port type), ``format_value`` (a value as BT.CPP's Any prints it
as std::string). Used by the script language (treewright.bt.script) and the executor (treewright.sim.engine).
"""
from __future__ import annotations

import math
import re
from collections import deque

from . import types as BTT
from .status import Status

#: type names whose entries hold text as it is (and BT::Any, which holds anything)
STRING_TYPES = frozenset(["std::string", "string", "str", "BT::Any", "Any", "AnyTypeAllowed"])


def is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, str)


def format_value(v) -> str:
    """A value as BT.CPP's Any would print it as std::string."""
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v) or math.isinf(v):
            return str(v)
        return "%f" % v
    if hasattr(v, "value") and hasattr(v, "name"):  # an Enum such as Status
        return str(v.value)
    return str(v)


# the one type table (treewright.bt.types): the names of each family of kinds
_INT_TYPES = frozenset(n for n, k in BTT.TYPE_KINDS.items() if k in BTT.SIGNED)
_UINT_TYPES = frozenset(n for n, k in BTT.TYPE_KINDS.items() if k in BTT.UNSIGNED or k == "stoul")
_FLOAT_TYPES = frozenset(n for n, k in BTT.TYPE_KINDS.items() if k in BTT.FLOATING)
_BOOL_TYPES = frozenset(n for n, k in BTT.TYPE_KINDS.items() if k == "bool")
_STATUS_TYPES = frozenset(n for n, k in BTT.TYPE_KINDS.items() if k == "status")
_SEQ_RE = re.compile(r"^(?:std::)?(?:shared_ptr<\s*)?(?:std::)?(vector|deque|list)<\s*(.+?)\s*>\s*>?$")


def norm_type(t: str | None) -> str | None:
    """A type name as written in a palette, without surrounding blanks or ``const``."""
    if not t:
        return None
    t = t.strip()
    for prefix in ("const ",):
        if t.startswith(prefix):
            t = t[len(prefix):]
    return t


def _seq_elem(t: str) -> str | None:
    m = _SEQ_RE.match(t.replace("std::shared_ptr<", "shared_ptr<"))
    return m.group(2) if m else None


def convert_from_string(s: str, type_name: str | None):
    """BT.CPP's convertFromString<T> for the port type names of a palette.

    Unknown (user) types stay strings: the leaf that declared them parses them.
    Raises ValueError with a message naming the type."""
    t = norm_type(type_name)
    if t is None or t in STRING_TYPES:
        return s
    k = BTT.kind(t)
    if k in BTT.NUMERIC or k in ("bool", "status", "stoul"):
        try:
            v = BTT.convert(k, s).value  # BT.CPP 4.10's convertFromString: "2.5" is 2 for an int
        except BTT.ConversionError as e:
            raise ValueError(f"{e} (port type {t})") from None
        return Status(v) if k == "status" else v
    if k == "pointer":  # BT.CPP cannot make a std::shared_ptr from text
        try:
            return BTT.convert(k, s).value
        except BTT.ConversionError as e:
            raise ValueError(f"{e} (port type {t}): can not convert this text") from None
    if k in BTT.COMPOSITES:  # BT.CPP's vectors and Nav2's messages, split at ';' as BT.CPP does
        try:
            v = BTT.convert(k, s).value
        except BTT.ConversionError as e:
            raise ValueError(f"{e} (port type {t})") from None
        if k.startswith("vector_") and isinstance(v, list):
            return deque(v)
        return s  # a message: the leaf that declared it reads the text
    elem = _seq_elem(t)
    if elem is not None:
        if s == "":
            return deque()
        return deque(convert_from_string(p, elem) for p in s.split(";"))
    return s


def convert_value(v, type_name: str | None):
    """Convert an already typed value to a port type (ints, doubles, bools, strings)."""
    t = norm_type(type_name)
    if v is None or t is None or t in ("BT::Any", "Any", "AnyTypeAllowed"):
        return v
    if isinstance(v, str):
        return convert_from_string(v, t)
    if t in STRING_TYPES:
        return format_value(v) if (is_number(v) or isinstance(v, Status)) else v
    if t in _INT_TYPES or t in _UINT_TYPES:
        if isinstance(v, bool):
            return int(v)
        if isinstance(v, int):
            if t in _UINT_TYPES and v < 0:
                raise ValueError(f"can't convert the negative value {v} to {t}")
            return v
        if isinstance(v, float):
            if v.is_integer():
                return int(v)
            raise ValueError(f"Invalid floating point to integer conversion ({v})")
        return v
    if t in _FLOAT_TYPES:
        if is_number(v):
            return float(v)
        return v
    if t in _BOOL_TYPES:
        if isinstance(v, bool):
            return v
        if isinstance(v, int):
            if v in (0, 1):
                return bool(v)
            raise ValueError(f"can't convert the integer {v} to bool")
        if isinstance(v, float):
            return v != 0.0
        return v
    if t in _STATUS_TYPES:
        return v
    elem = _seq_elem(t)
    if elem is not None and isinstance(v, (list, tuple)):
        return deque(v)
    return v
