"""Whole-file rules: SubTree recursion (BT301) and blackboard flow (BT104, BT105)."""
from __future__ import annotations

import os

from ..bt import types as BT
from ..bt import version as V
from .context import CheckContext
from .diagnostic import Severity
from .nodes import Flow


def check_cycles(ctx: CheckContext, flow: Flow) -> None:
    """BT301: a SubTree call that closes a cycle. Depth-first over the call graph without recursion
    (a file may chain thousands of trees), reporting each call that leads back onto the current path.
    Trees of included files take part (BehaviorTree.CPP loads them into the same factory): a cycle through
    them is reported at a call of this file on it, else at the call of this file that leads into it."""
    graph: dict[str, list[tuple[str, object, int | None]]] = {}
    for caller, callee, el, index in flow.calls:
        graph.setdefault(caller, []).append((callee, el, index))
    local = list(graph)
    doc = ctx.doc
    included = getattr(doc, "included_trees", {})
    for calls in (getattr(doc, "included_calls", {}), getattr(doc, "project_calls", {})):
        for tid, callees in calls.items():
            if tid not in doc.trees and tid not in graph:  # a tree of this file wins over one of the same ID
                graph[tid] = [(c, None, None) for c in callees]
    included = {**getattr(doc, "project_trees", {}), **included}
    done: set[str] = set()
    reported = set()
    for start in local:
        if start in done:
            continue
        path = [start]  # the trees on the current call path, and where each sits in it
        at = {start: 0}
        via: list[tuple[object, int | None]] = [(None, None)]  # the call that led to each tree on the path
        stack = [iter(graph.get(start, ()))]
        while stack:
            step = next(stack[-1], None)
            if step is None:  # this tree's calls are all explored
                stack.pop()
                done.add(path[-1])
                del at[path.pop()]
                via.pop()
                continue
            callee, el, index = step
            if callee in at:
                first = at[callee]
                on_cycle = via[first + 1:] + [(el, index)]
                here = next((c for c in reversed(on_cycle) if c[0] is not None), None) \
                    or next((c for c in reversed(via[: first + 1]) if c[0] is not None), None)
                if here is not None and id(here[0]) not in reported:
                    at_el, at_index = here
                    reported.add(id(at_el))
                    cycle = path[first:] + [callee]
                    where = sorted({t for t in cycle if t not in doc.trees and t in included})
                    note = (" (" + ", ".join(f"{t} from {os.path.basename(included[t])}" for t in where) + ")") if where else ""
                    ctx.parsed.hint(at_el, at_index)
                    ctx.report(
                        "BT301",
                        Severity.ERROR,
                        f"Recursive SubTree: {_cycle_text(cycle)}{note}. "
                        "BehaviorTree.CPP refuses trees that call themselves; break the cycle.",
                        ctx.attr_value_span(at_el, "ID"),
                    )
            elif callee not in done and (callee in doc.trees or callee in included):
                at[callee] = len(path)
                path.append(callee)
                via.append((el, index))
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
    reported: set[str] = set()
    polymorphic = V.has(ctx.palette.version, "polymorphic_inputs")
    for key, (type1, el1, _a1, index1, _d1), (tname, el, attr, index, direction) in flow.conflicts:
        if key in reported:  # BT.CPP stops at the first conflict of an entry
            continue
        reported.add(key)
        hint(el1, index1)
        line = ctx.line_of(el1)
        hint(el, index)
        if polymorphic and direction == "input" and BT.application_type(type1) and BT.application_type(tname):
            ctx.report(
                "BT105",
                Severity.WARNING,
                f"Blackboard entry {{{key}}} was created with type [{type1}] (line {line}) and is read here as [{tname}]: "
                f"BehaviorTree.CPP accepts that only when your program registers a polymorphic cast between them "
                f"(factory.registerPolymorphicCast<{_short(type1)}, {_short(tname)}>()), otherwise \"The creation of the "
                "tree failed because the port ... was used somewhere else\". Register the cast, or use one type.",
                ctx.attr_value_span(el, attr),
            )
            continue
        ctx.report(
            "BT105",
            Severity.ERROR,
            f"The creation of the tree failed because the port [{key}] was initially created with type [{type1}] "
            f"(line {line}) and, later type [{tname}] was used somewhere else: BehaviorTree.CPP locks an entry's "
            "type at its first typed port (only a std::string entry may feed other types, and no numeric casts "
            "are made between ports). Use two entries, or make the types match.",
            ctx.attr_value_span(el, attr),
        )


def _short(t: str) -> str:
    """Cat::Ptr -> Cat, std::shared_ptr<Cat> -> Cat (the class a polymorphic cast names)."""
    t = t.strip()
    if t.endswith("::Ptr"):
        return t[:-5]
    if t.startswith("std::shared_ptr<") and t.endswith(">"):
        return t[16:-1].strip()
    return t
