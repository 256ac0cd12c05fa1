"""Which BehaviorTree.CPP release a check follows (``treewright.btcppVersion``, ``--btcpp-version``).

The rules that changed between 4.6 and 4.10 (read from BT.CPP's CHANGELOG and sources) are named
features here; each rule asks ``has(version, FEATURE)``. A file's ``BTCPP_format="3"`` picks the v3
built-ins whatever the version (treewright.bt.palette).
"""
from __future__ import annotations

import re

DEFAULT = (4, 10, 0)
OLDEST = (4, 0, 0)

#: feature -> the first release that has it
FEATURES = {
    # "Additional XML verification for ReactiveSequence nodes" (#885, #1000): at most one AsyncSequence
    # child, and every child written in the compact form (an explicit <Action ID=...> child is "Unknown
    # node type: Action")
    "reactive_async_children": (4, 7, 0),
    # "add new name validation rules" (docs/name_validation_rules.md): Root/root reserved, forbidden
    # characters in tree, model and port names
    "name_rules": (4, 8, 4),
    # "Fullpath fix" (#1053): two SubTrees with the same name in one tree are refused
    "duplicate_subtree_path": (4, 8, 4),
    # "Add polymorphic shared_ptr port support" (#943): an input port may read an entry of another class
    # when the program registers a cast between them
    "polymorphic_inputs": (4, 9, 0),
    # "Add TryCatch control node"
    "trycatch": (4, 9, 0),
    # "reject trailing characters in SwitchNode numeric comparison" (#1178)
    "switch_exact_numbers": (4, 10, 0),
}

_VERSION = re.compile(r"\s*v?(\d+)\.(\d+)(?:\.(\d+))?\s*")


def parse(text: str | None) -> tuple[int, int, int]:
    """'4.10' -> (4, 10, 0); None or '' -> DEFAULT. ValueError names what is accepted."""
    if text is None or not str(text).strip():
        return DEFAULT
    m = _VERSION.fullmatch(str(text))
    if not m or (int(m.group(1)), int(m.group(2))) < OLDEST[:2] or int(m.group(1)) != 4:
        raise ValueError(f"BehaviorTree.CPP version {text!r} is not one Treewright knows: give 4.0 to 4.10 (e.g. 4.10 or 4.6.2)")
    return int(m.group(1)), int(m.group(2)), int(m.group(3) or 0)


def has(version: tuple[int, int, int] | None, feature: str) -> bool:
    return (version or DEFAULT) >= FEATURES[feature]


def label(version: tuple[int, int, int] | None) -> str:
    v = version or DEFAULT
    return f"{v[0]}.{v[1]}" if v[2] == 0 else f"{v[0]}.{v[1]}.{v[2]}"
