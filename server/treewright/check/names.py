"""Reserved and forbidden names (BT2xx): tree IDs, model IDs and port names (treewright.bt.names)."""
from __future__ import annotations

from ..bt import version as V
from ..bt.names import model_name_problem, port_name_problem
from ..bt.palette import CATEGORIES, MODEL_INFO_TAGS, PORT_TAGS
from .context import CheckContext
from .diagnostic import Severity


def name_problem(value: str, port: bool = False, version: tuple | None = None) -> str | None:
    """BT.CPP's own message for a name it refuses (its name rules of 4.8.4 on), or None. Before 4.8.4
    only empty names and, for ports, the reserved attributes and a leading digit are refused."""
    why = port_name_problem(value) if port else model_name_problem(value)
    if why is None or V.has(version, "name_rules"):
        return why
    if not value:
        return why
    if port and ("cannot start with a digit" in why or "reserved attribute" in why):
        return why
    return None


def check_name(ctx: CheckContext, el, attr: str, value: str, what: str, port: bool = False) -> None:
    version = ctx.palette.version
    why = name_problem(value, port, version)
    if why:
        clean = "".join(c if c.isalnum() or c == "_" else "_" for c in value) or ("MainTree" if not port else "value")
        if clean in ("Root", "root"):
            clean = "MainTree"
        ctx.report(
            "BT200",
            Severity.ERROR,
            f'BehaviorTree.CPP {V.label(version)} refuses the {what} "{value}": "{why}". '
            f"Choose a name of letters, digits and underscores, such as {clean}.",
            ctx.attr_value_span(el, attr),
        )


def check_models(ctx: CheckContext) -> None:
    """Names inside the document's <TreeNodesModel>."""
    conflicts: dict[str, list] = {}
    for c in ctx.palette.conflicts:
        if c.source == "document":
            conflicts.setdefault(c.name, []).append(c)
    for tnm in ctx.doc.models_elements:
        for m in tnm:
            if not isinstance(m.tag, str):
                continue
            if m.tag not in CATEGORIES:
                ctx.report(
                    "BT025",
                    Severity.WARNING,
                    f"<{m.tag}> is not a model kind: use Action, Condition, Control, Decorator or SubTree.",
                    ctx.name_span(m),
                )
                continue
            mid = m.get("ID")
            if mid is None:
                ctx.report("BT031", Severity.ERROR, f"This <{m.tag}> model has no ID: add ID=\"NodeName\".", ctx.name_span(m))
            else:
                check_name(ctx, m, "ID", mid, f"{m.tag} model ID")
                for c in conflicts.get(mid, ()):
                    if c.category == m.tag:
                        ctx.report("BT026", Severity.WARNING, ctx.palette.conflict_message(c), ctx.attr_value_span(m, "ID"))
                        break
            for p in m:
                if not isinstance(p.tag, str):
                    continue
                if p.tag in PORT_TAGS:
                    pn = p.get("name")
                    if pn is None:
                        ctx.report("BT200", Severity.ERROR, f"This <{p.tag}> has no name: add name=\"...\".", ctx.name_span(p))
                    else:
                        check_name(ctx, p, "name", pn, "port name", port=True)
                elif p.tag not in MODEL_INFO_TAGS:
                    ctx.report(
                        "BT025",
                        Severity.WARNING,
                        f"<{p.tag}> is not a port tag, so this port is ignored: write <input_port>, <output_port>, "
                        "<inout_port> or <bidirectional_port>.",
                        ctx.name_span(p),
                    )
