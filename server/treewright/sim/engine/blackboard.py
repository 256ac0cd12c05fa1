"""BT.CPP's Blackboard (blackboard.cpp): entries with a type and an update counter, SubTree remapping,
and the glue between a port's string and an entry: ``{key}`` pointers, a SubTree's literal remappings.
Converting a value to a port type is treewright.bt.values."""
from __future__ import annotations

import re

from ...bt.values import convert_value, norm_type
from .errors import PortError

INT_RE = re.compile(r"[+-]?\d+$")

#: an optional port that is not set (Node.get_input with required=False)
MISSING = object()


# ---------------------------------------------------------------------------
# ports pointing to the blackboard

def is_pointer(raw: str) -> bool:
    return len(raw) >= 3 and raw[0] == "{" and raw[-1] == "}"


def strip_pointer(raw: str) -> str:
    return raw[1:-1].strip()


# ---------------------------------------------------------------------------
# blackboard

class Entry:
    __slots__ = ("value", "type", "seq", "stamp", "_bb")

    def __init__(self, value=None, type_name: str | None = None, bb=None):
        self.value = value
        self.type = norm_type(type_name)
        self.seq = 0
        self.stamp = 0.0
        self._bb = bb

    def touch(self):
        self.seq += 1
        if self._bb is not None:
            self.stamp = self._bb._now()

    def __repr__(self):
        return f"Entry({self.value!r}, type={self.type!r}, seq={self.seq})"


class Blackboard:
    """BT.CPP's Blackboard: entries with a type and an update counter; SubTree
    blackboards remap keys to their parent, or share all (``_autoremap``);
    ``@key`` always means the root blackboard; keys starting with ``_`` are private."""

    def __init__(self, parent: "Blackboard | None" = None, values: dict | None = None, clock=None,
                 enums: dict[str, int] | None = None):
        self.parent = parent
        self._enums = dict(enums) if enums else None
        self.entries: dict[str, Entry] = {}
        self.remap: dict[str, str] = {}
        self.autoremap = False
        self.clock = clock if clock is not None else (parent.clock if parent else None)
        for k, v in (values or {}).items():
            self.set(k, v)

    def _now(self) -> float:
        return self.clock.now if self.clock is not None else 0.0

    @property
    def enums(self) -> dict[str, int] | None:
        """Scripting enums (BT.CPP's registerScriptingEnum), shared by the whole tree."""
        return self.root._enums

    @enums.setter
    def enums(self, value):
        self.root._enums = dict(value) if value else None

    @property
    def root(self) -> "Blackboard":
        b = self
        while b.parent is not None:
            b = b.parent
        return b

    def get_entry(self, key: str) -> Entry | None:
        if key.startswith("@"):
            return self.root.get_entry(key[1:])
        e = self.entries.get(key)
        if e is not None:
            return e
        if self.parent is not None:
            ext = self.remap.get(key)
            if ext is not None:
                return self.parent.get_entry(ext)
            if self.autoremap and not key.startswith("_"):
                return self.parent.get_entry(key)
        return None

    def create_entry(self, key: str, type_name: str | None = None) -> Entry:
        if key.startswith("@"):
            return self.root.create_entry(key[1:], type_name)
        e = self.entries.get(key)
        if e is not None:
            return e
        if self.parent is not None:
            ext = self.remap.get(key)
            if ext is not None:
                return self.parent.create_entry(ext, type_name)
            if self.autoremap and not key.startswith("_"):
                return self.parent.create_entry(key, type_name)
        e = Entry(None, type_name, self)
        self.entries[key] = e
        return e

    # convenient dict-like API for leaves and tests
    def get(self, key: str, default=None):
        e = self.get_entry(key)
        return default if e is None or e.value is None else e.value

    def __getitem__(self, key: str):
        e = self.get_entry(key)
        if e is None or e.value is None:
            raise KeyError(key)
        return e.value

    def __contains__(self, key: str) -> bool:
        e = self.get_entry(key)
        return e is not None and e.value is not None

    def set(self, key: str, value) -> None:
        e = self.get_entry(key) or self.create_entry(key)
        if e.type is not None:
            try:
                value = convert_value(value, e.type)
            except ValueError as err:
                raise PortError(f"blackboard entry [{key}] has type [{e.type}]: {err}") from None
        e.value = value
        e.touch()

    __setitem__ = set

    def unset(self, key: str) -> None:
        if key.startswith("@"):
            self.root.unset(key[1:])
            return
        if key in self.entries:
            del self.entries[key]
            return
        if self.parent is not None:
            ext = self.remap.get(key)
            if ext is not None:
                self.parent.unset(ext)
            elif self.autoremap and not key.startswith("_"):
                self.parent.unset(key)

    def keys(self) -> list[str]:
        return [k for k, e in self.entries.items() if e.value is not None]

    def to_dict(self) -> dict:
        return {k: e.value for k, e in self.entries.items() if e.value is not None}

    def __repr__(self):
        return f"Blackboard({self.to_dict()!r})"


def literal_value(s: str):
    """A SubTree's constant remapping, typed as BT.CPP 4.10 stores it (int, then double, else string)."""
    if s and "." not in s and "e" not in s and "E" not in s and INT_RE.match(s):
        return int(s)
    if s:
        try:
            if re.match(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?\s*$", s):
                return float(s)
        except ValueError:  # pragma: no cover
            pass
    return s
