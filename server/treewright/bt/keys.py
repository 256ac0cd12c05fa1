"""Blackboard keys in port values: BehaviorTree.CPP's syntax, one place for the validator and the editor.

A port value ``{key}`` names the blackboard entry ``key`` (``{@key}``: the root blackboard's), ``{=}`` the
entry named like the port; any other value is a literal. BehaviorTree.CPP reads a key at load only when the
value is ``{`` ... ``}`` exactly (load_pointer), and when the node runs after trimming spaces (runtime_key).
"""
from __future__ import annotations

import re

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


def load_pointer(value: str) -> bool:
    """BT.CPP's test when it loads a port value: at least 3 characters, '{' first and '}' last (no
    trimming); any other value of a strongly typed port is converted right away, and must convert."""
    return len(value) >= 3 and value[0] == "{" and value[-1] == "}"


def runtime_key(value: str) -> str | None:
    """The entry BT.CPP's TreeNode::getRemappedKey reads when the node runs: '{=}' and '=' name the port
    itself ('='); otherwise the value without its leading and trailing spaces must be '{...}' of at least
    3 characters, and the key is what lies between the braces, as it is. None: a literal."""
    if value == "{=}" or value == "=":
        return "="
    v = value.strip(" ")
    if len(v) >= 3 and v[0] == "{" and v[-1] == "}":
        inner = v[1:-1]
        return inner[1:] if inner.startswith("@") and len(inner) > 1 else inner
    return None

