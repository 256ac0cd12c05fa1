"""Whole-file rules: SubTree recursion (BT301) and blackboard flow (BT104, BT105)."""
from __future__ import annotations

from .context import CheckContext
from .diagnostic import Severity
from .nodes import Flow


def check_cycles(ctx: CheckContext, flow: Flow) -> None:
    """BT301: a SubTree call that closes a cycle. Depth-first over the call graph without recursion
    (a file may chain thousands of trees), reporting each call that leads back onto the current path."""
    graph: dict[str, list[tuple[str, object, int]]] = {}
    for caller, callee, el, index in flow.calls:
        graph.setdefault(caller, []).append((callee, el, index))
    done: set[str] = set()
    reported = set()
    for start in list(graph):
        if start in done:
            continue
        path = [start]  # the trees on the current call path, and where each sits in it
        at = {start: 0}
        stack = [iter(graph.get(start, ()))]
        while stack:
            step = next(stack[-1], None)
            if step is None:  # this tree's calls are all explored
                stack.pop()
                done.add(path[-1])
                del at[path.pop()]
                continue
            callee, el, index = step
            if callee in at:
                if id(el) not in reported:
                    reported.add(id(el))
                    ctx.parsed.hint(el, index)
                    ctx.report(
                        "BT301",
                        Severity.ERROR,
                        f"Recursive SubTree: {_cycle_text(path[at[callee]:] + [callee])}. "
                        "BehaviorTree.CPP refuses trees that call themselves; break the cycle.",
                        ctx.attr_value_span(el, "ID"),
                    )
            elif callee not in done and callee in ctx.doc.trees:
                at[callee] = len(path)
                path.append(callee)
                stack.append(iter(graph.get(callee, ())))


def _cycle_text(cycle: list[str]) -> str:
    """A -> B -> A; a long cycle shows its ends only."""
    if len(cycle) <= 12:
        return " -> ".join(cycle)
    return " -> ".join(cycle[:5]) + f" -> ... ({len(cycle) - 10} more) -> " + " -> ".join(cycle[-5:])


def check_blackboard(ctx: CheckContext, flow: Flow) -> None:
    written = flow.writes
    hint = ctx.parsed.hint
    for key, el, attr, index in flow.reads:
        if key not in written:
            hint(el, index)
            ctx.report(
                "BT104",
                Severity.WARNING,
                f"Blackboard entry {{{key}}} is read here but nothing in this file writes it: "
                "set it with <SetBlackboard>, a Script, or an output port, unless your application writes it before the first tick.",
                ctx.attr_value_span(el, attr),
            )
    for key, uses in flow.key_types.items():
        if len(uses) > 1:  # the first use sets the type; the first use of another type conflicts
            (_k1, (type1, el1, _a1, index1)), (_k2, (tname, el, attr, index)) = list(uses.items())[:2]
            hint(el1, index1)
            line = ctx.line_of(el1)
            hint(el, index)
            ctx.report(
                "BT105",
                Severity.ERROR,
                f"Blackboard entry {{{key}}} is used as {tname} here but as {type1} at line {line}: "
                "BehaviorTree.CPP refuses one entry with two types. Use two entries.",
                ctx.attr_value_span(el, attr),
            )
