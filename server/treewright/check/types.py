"""Port types: normalising BT.CPP / Groot2 type names and checking literal values."""
from __future__ import annotations

from functools import lru_cache

from ..bt import types as BT
from ..bt.keys import blackboard_key, load_pointer, malformed_key, runtime_key  # noqa: F401  the validator's names

#: the validator's coarse kinds of the one table in treewright.bt.types (fine kind -> coarse kind)
_COARSE = {**{k: "int" for k in BT.SIGNED}, **{k: "uint" for k in BT.UNSIGNED}, "double": "double", "float": "double",
           "stoul": "uint", "bool": "bool", "string": "string", "status": "status", "any": "any"}
#: coarse kind -> the fine kind a literal of it is judged as (the widest of its family)
_FINE = {"int": "int64", "uint": "uint64", "double": "double", "bool": "bool", "status": "status"}
_COARSE.update({k: k for k in BT.COMPOSITES})  # vectors and Nav2 messages: their own kind
_COARSE["pointer"] = "pointer"
_KINDS = {name: _COARSE[k] for name, k in BT.TYPE_KINDS.items()}
BOOLS = BT.BOOL_TRUE | BT.BOOL_FALSE
STATUSES = set(BT.STATUSES)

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
    return _COARSE.get(BT.kind(type_name))


def fine_kind(type_name: str | None) -> str | None:
    """The kind of treewright.bt.types (int32, uint8, double, ...); None for an application type."""
    return BT.kind(type_name)


@lru_cache(maxsize=65536)
def literal_ok(kind_: str | None, value: str) -> bool:
    """Does BT.CPP read the whole value as this kind (coarse or fine)? A partial read ("2.5" as int) is
    not ok here: the validator tells it apart with judge()."""
    if kind_ in (None, "string", "any"):
        return True
    try:
        return not BT.convert(_FINE.get(kind_, kind_), value).partial
    except BT.ConversionError:
        return False


@lru_cache(maxsize=65536)
def judge(fine: str | None, value: str) -> tuple[str, object]:
    """('ok', value) | ('partial', Conversion) | ('bad', BT.CPP's message) for a literal of a fine kind."""
    if fine in (None, "string", "any"):
        return "ok", value
    try:
        c = BT.convert(fine, value)
    except BT.ConversionError as e:
        return "bad", str(e)
    return ("partial", c) if c.partial else ("ok", c.value)


def converts_text(fine: str | None) -> bool:
    """Does BT.CPP convert a literal of this kind at load (a strongly typed port with a converter that
    Treewright knows)?"""
    return fine not in (None, "string", "any")
