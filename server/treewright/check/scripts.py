"""BehaviorTree.CPP scripts inside attributes (BT107): syntax, and which entries they write.

Scripts appear in Script/ScriptCondition `code`, Precondition `if` and the
pre/post-condition attributes (_skipIf, _onSuccess, ...). BT.CPP parses them
when the tree is created and refuses a script that does not parse; the parser
is the executor's own (treewright.bt.script), so check and simulation agree.
"""
from __future__ import annotations

from ..bt.script import ScriptSyntaxError, parse_script
from ..bt.text import Span
from .context import CheckContext
from .diagnostic import Severity

#: node type -> its ports that hold scripts
SCRIPT_PORTS = {"Script": ("code",), "ScriptCondition": ("code",), "Precondition": ("if",)}


def _walk(node, out: list[str]) -> None:
    """The entries assignments under node write, in source order; iterative (an AST may be wide or deep)."""
    todo = [node]
    while todo:
        node = todo.pop()
        if type(node).__name__ == "Assignment":
            target = getattr(node, "target", None)
            if type(target).__name__ == "Name":
                out.append(target.name.lstrip("@"))
        kids = []
        for slot in getattr(type(node), "__slots__", ()):
            child = getattr(node, slot, None)
            if isinstance(child, list):
                kids.extend(c for c in child if hasattr(c, "evaluate"))
            elif hasattr(child, "evaluate"):
                kids.append(child)
        todo.extend(reversed(kids))


def _shown(code: str, limit: int = 80) -> str:
    """The script as a message quotes it: whole when short, its ends when long."""
    if len(code) <= limit:
        return repr(code)
    return repr(code[: limit * 3 // 4]) + f" ... ({len(code):,} characters) ... " + repr(code[-limit // 4 :])


def script_writes(code: str) -> list[str]:
    """Entries a script assigns; [] when it does not parse."""
    try:
        script = parse_script(code)
    except ScriptSyntaxError:
        return []
    out: list[str] = []
    for s in script.statements:
        _walk(s, out)
    return out


def check_script(ctx: CheckContext, el, attr: str, code: str, what: str) -> list[str]:
    """Report a script that does not parse; return the entries it writes."""
    try:
        parse_script(code)
    except ScriptSyntaxError as e:
        a = ctx.parsed.attr_pos(el, attr)
        span = ctx.attr_value_span(el, attr)
        if a is not None and ctx.parsed.text[a.value_span.start : a.value_span.end] == code:
            at = min(a.value_span.start + getattr(e, "pos", 0), a.value_span.end)
            span = Span(at, min(at + 1, a.value_span.end)) if a.value_span.end > at else Span(a.value_span.start, a.value_span.end)
        ctx.report(
            "BT107",
            Severity.ERROR,
            f"The {what} {_shown(code)} is not a valid BehaviorTree.CPP script: {e}. "
            "Scripts use := to create an entry, == to compare, && and || for logic, 'single quotes' for strings.",
            span,
        )
        return []
    return script_writes(code)
