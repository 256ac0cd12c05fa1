"""Whole-file rules: SubTree recursion (BT301) and blackboard flow (BT104, BT105)."""
from __future__ import annotations

from .context import CheckContext
from .diagnostic import Severity
from .nodes import Flow


def check_cycles(ctx: CheckContext, flow: Flow) -> None:
    graph: dict[str, list[tuple[str, object]]] = {}
    for caller, callee, el, index in flow.calls:
        graph.setdefault(caller, []).append((callee, el, index))
    state: dict[str, int] = {}  # 1 = on stack, 2 = done
    reported = set()

    def visit(tid: str, path: list[str]):
        state[tid] = 1
        for callee, el, index in graph.get(tid, []):
            if state.get(callee) == 1:
                cycle = path[path.index(callee):] + [callee]
                if id(el) not in reported:
                    reported.add(id(el))
                    ctx.parsed.hint(el, index)
                    ctx.report(
                        "BT301",
                        Severity.ERROR,
                        "Recursive SubTree: " + " -> ".join(cycle) + ". BehaviorTree.CPP refuses trees that call themselves; break the cycle.",
                        ctx.attr_value_span(el, "ID"),
                    )
            elif state.get(callee) is None and callee in ctx.doc.trees:
                visit(callee, path + [callee])
        state[tid] = 2

    for tid in list(graph):
        if state.get(tid) is None:
            visit(tid, [tid])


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
