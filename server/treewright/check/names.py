"""Reserved and forbidden names (BT2xx): tree IDs, model IDs and port names."""
from __future__ import annotations

from ..bt.palette import RESERVED_ATTRS
from .context import CheckContext
from .diagnostic import Severity

FORBIDDEN = set(" \t\n\r<>&\"'/\\:*?|.")


def name_problem(value: str, port: bool = False) -> str | None:
    if not value:
        return "is empty"
    if value == "Root":
        return 'is "Root", a name BehaviorTree.CPP reserves'
    bad = sorted({c for c in value if c in FORBIDDEN})
    if bad:
        shown = " ".join(repr(c) for c in bad)
        return f"contains characters BehaviorTree.CPP forbids in names ({shown})"
    if port:
        if value[0].isdigit():
            return "starts with a digit"
        if value in RESERVED_ATTRS:
            return f'is "{value}", an attribute every node reserves'
    return None


def check_name(ctx: CheckContext, el, attr: str, value: str, what: str, port: bool = False) -> None:
    why = name_problem(value, port)
    if why:
        ctx.report(
            "BT200",
            Severity.ERROR,
            f'The {what} "{value}" {why}: choose a name of letters, digits and underscores.',
            ctx.attr_value_span(el, attr),
        )


def check_models(ctx: CheckContext) -> None:
    """Names inside the document's <TreeNodesModel>."""
    from ..bt.palette import CATEGORIES, PORT_TAGS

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
                if isinstance(p.tag, str) and p.tag in PORT_TAGS:
                    pn = p.get("name")
                    if pn is None:
                        ctx.report("BT200", Severity.ERROR, f"This <{p.tag}> has no name: add name=\"...\".", ctx.name_span(p))
                    else:
                        check_name(ctx, p, "name", pn, "port name", port=True)
