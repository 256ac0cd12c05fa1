"""BehaviorTree.CPP's name rules (docs/name_validation_rules.md, src/basic_types.cpp, xml_parsing.cpp).

Model names (node types, tree IDs, SubTree IDs) and port names may not be empty, may not hold
``space tab newline CR < > & " ' / \\ : * ? | .`` nor control characters (bytes past 0x7F, UTF-8, are
allowed); ``Root`` and ``root`` are reserved model names; a port name starts with a letter and is not a
reserved attribute. These rules are enforced from BT.CPP 4.8.4 on (see treewright.bt.version). An
attribute of a node that is no allowed port name and no reserved attribute (``_anything``, say) is kept
by BT.CPP as an "other attribute": it is not a port and is never an error.
"""
from __future__ import annotations

FORBIDDEN_CHARS = frozenset(" \t\n\r<>&\"'/\\:*?|.")
PRECONDITIONS = ("_failureIf", "_successIf", "_skipIf", "_while")
POSTCONDITIONS = ("_onHalted", "_onFailure", "_onSuccess", "_post")
#: BT.CPP's IsReservedAttribute
RESERVED_ATTRIBUTES = frozenset(["name", "ID", "_autoremap", *PRECONDITIONS, *POSTCONDITIONS])
RESERVED_MODEL_NAMES = frozenset(["Root", "root"])


def forbidden_char(name: str) -> str | None:
    """The first character BT.CPP's findForbiddenChar refuses, or None."""
    for c in name:
        o = ord(c)
        if o < 0x80 and (c in FORBIDDEN_CHARS or o < 32 or o == 127):
            return c
    return None


def describe_char(c: str) -> str:
    """BT.CPP's formatForbiddenChar."""
    o = ord(c)
    return f"control character (ASCII {o})" if o < 32 or o == 127 else f"'{c}'"


def allowed_port_name(name: str) -> bool:
    """BT.CPP's IsAllowedPortName: the attributes it takes as ports."""
    return bool(name) and name[0].isascii() and name[0].isalpha() and forbidden_char(name) is None \
        and name not in RESERVED_ATTRIBUTES


def model_name_problem(name: str) -> str | None:
    """BT.CPP's validateModelName message tail, or None."""
    if not name:
        return "Model/Node type name cannot be empty"
    if name in RESERVED_MODEL_NAMES:
        return "'Root' is a reserved name and cannot be used as a node type"
    c = forbidden_char(name)
    if c is not None:
        return f"Model name '{name}' contains forbidden character {describe_char(c)}"
    return None


def port_name_problem(name: str) -> str | None:
    """BT.CPP's validatePortName message tail, or None."""
    if not name:
        return "Port name cannot be empty"
    if name[0].isdigit():
        return f"Port name '{name}' cannot start with a digit"
    c = forbidden_char(name)
    if c is not None:
        return f"Port name '{name}' contains forbidden character {describe_char(c)}"
    if name in RESERVED_ATTRIBUTES:
        return f"Port name '{name}' is a reserved attribute name"
    return None
