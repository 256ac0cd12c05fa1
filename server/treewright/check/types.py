"""Port types: normalising BT.CPP / Groot2 type names and checking literal values."""
from __future__ import annotations

import re
from functools import lru_cache

_INT = re.compile(r"[+-]?\d+")
_UINT = re.compile(r"\+?\d+")
_FLOAT = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?|[+-]?(inf|nan)", re.I)
BOOLS = {"true", "false", "TRUE", "FALSE", "True", "False", "1", "0"}
STATUSES = {"SUCCESS", "FAILURE", "RUNNING", "IDLE", "SKIPPED"}

_KINDS = {
    "int": "int", "int32": "int", "int32_t": "int", "int64": "int", "int64_t": "int", "long": "int", "short": "int",
    "int8": "int", "int16": "int", "int8_t": "int", "int16_t": "int", "long long": "int", "signed char": "int",
    "unsigned": "uint", "unsigned int": "uint", "uint": "uint", "uint8": "uint", "uint16": "uint", "uint32": "uint",
    "uint64": "uint", "uint8_t": "uint", "uint16_t": "uint", "uint32_t": "uint", "uint64_t": "uint", "size_t": "uint",
    "unsigned long": "uint", "unsigned short": "uint", "unsigned char": "uint",
    "double": "double", "float": "double",
    "bool": "bool",
    "std::string": "string", "string": "string", "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >": "string",
    "NodeStatus": "status", "BT::NodeStatus": "status",
    "chrono::milliseconds": "uint", "std::chrono::milliseconds": "uint", "std::chrono::duration<long, std::ratio<1l, 1000l> >": "uint",
    "chrono::seconds": "uint", "std::chrono::seconds": "uint",
    "BT::Any": "any", "Any": "any", "AnyTypeAllowed": "any", "BT::AnyTypeAllowed": "any",
}

EXAMPLES = {
    "int": "a whole number such as 3",
    "uint": "a whole number, 0 or more, such as 1000",
    "double": "a number such as 0.5",
    "bool": "true or false",
    "status": "one of SUCCESS, FAILURE, RUNNING, SKIPPED",
}


@lru_cache(maxsize=4096)
def kind(type_name: str | None) -> str | None:
    """int | uint | double | bool | string | status | any | None (unknown/custom type)."""
    if not type_name:
        return None
    t = type_name.strip()
    return _KINDS.get(t)


@lru_cache(maxsize=65536)
def literal_ok(kind_: str | None, value: str) -> bool:
    if kind_ in (None, "string", "any"):
        return True
    v = value.strip()
    if kind_ == "int":
        return bool(_INT.fullmatch(v))
    if kind_ == "uint":
        return bool(_UINT.fullmatch(v))
    if kind_ == "double":
        return bool(_FLOAT.fullmatch(v))
    if kind_ == "bool":
        return v in BOOLS
    if kind_ == "status":
        return v in STATUSES
    return True


_KEY = re.compile(r"\{(@?)([^{}\s]+)\}|\{=\}")


def blackboard_key(value: str) -> str | None:
    """'{goal}' -> 'goal', '{@goal}' -> 'goal' (root), '{=}' -> '=', otherwise None."""
    if len(value) >= 2 and value[0] == "{" and value[-1] == "}":
        m = _KEY.fullmatch(value)
        if m:
            return "=" if value == "{=}" else m.group(2)
    return None


def malformed_key(value: str) -> str | None:
    """A message if value looks like a blackboard pointer but is not a valid one."""
    v = value
    if "{" not in v and "}" not in v:
        return None
    if blackboard_key(v) is not None:
        return None
    if v.startswith("{") and not v.endswith("}"):
        return "is missing its closing '}'"
    if v.endswith("}") and not v.startswith("{"):
        return "is missing its opening '{'"
    if v in ("{}", "{@}"):
        return "names no blackboard entry"
    if v.startswith("{") and v.endswith("}"):
        inner = v[1:-1]
        if "{" in inner or "}" in inner:
            return "has nested braces"
        if inner != inner.strip() or any(c.isspace() for c in inner):
            return "has blanks inside the braces"
    return None
