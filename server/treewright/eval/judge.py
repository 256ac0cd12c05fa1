"""The judges of one tree: Treewright's validator, BehaviorTree.CPP's own loader
(through behaviortreepy, where the tree allows it) and the task's simulation."""
from __future__ import annotations

import time

from lxml import etree

from ..bt.palette import Palette
from ..check import check_text
from ..check.diagnostic import Severity
from ..sim.api import simulate

#: attributes that are not ports (BT.CPP's reserved names)
RESERVED = {"name", "ID", "_autoremap", "_failureIf", "_successIf", "_skipIf", "_while",
            "_onHalted", "_onFailure", "_onSuccess", "_post", "_description", "_uid", "_fullpath"}
EXPLICIT = {"Action", "Condition", "Control", "Decorator", "SubTree"}


def judge_validator(text: str, palette: Palette) -> dict:
    """Treewright's checker against the task's palette: ok = no error."""
    t0 = time.perf_counter()
    _doc, diags = check_text(text, palette)
    errors = [d for d in diags if d.severity == Severity.ERROR]
    return {
        "ok": not errors, "errors": len(errors),
        "warnings": sum(1 for d in diags if d.severity == Severity.WARNING),
        "codes": sorted({d.code for d in errors}),
        "first_errors": [f"{d.code}: {d.message}" for d in errors[:5]],
        "seconds": round(time.perf_counter() - t0, 4),
    }


def _node_id(el) -> str | None:
    tag = el.tag if isinstance(el.tag, str) else None
    if tag is None:
        return None
    if tag in EXPLICIT:
        return el.get("ID")
    return tag


def btcpp_applicability(text: str, palette: Palette) -> str | None:
    """None when BT.CPP can judge the tree with the palette's nodes registered from Python
    (no ports), else why not. Port attributes on built-in nodes are fine (BT.CPP knows them)."""
    try:
        root = etree.fromstring(text.encode("utf-8"), etree.XMLParser(remove_comments=True, resolve_entities=False))
    except etree.XMLSyntaxError:
        return None  # BT.CPP's parser rejects it: a real verdict
    user = palette.user
    for bt in root.iter("BehaviorTree"):
        for el in bt.iter():
            nid = _node_id(el)
            if nid is None or nid not in user:
                continue
            model = user[nid]
            if model.category not in ("Action", "Condition"):
                return f"{nid} is a {model.category}: only actions and conditions can be registered from Python"
            ports = [a for a in el.attrib if a not in RESERVED]
            if ports:
                return (f"{nid} carries ports ({', '.join(ports)}): nodes registered from Python have no ports, "
                        "so BT.CPP would reject the tree for a reason that is not the tree's")
    return None


def judge_btcpp(text: str, palette: Palette) -> dict:
    """Load the tree with BehaviorTree.CPP (create_tree_from_text: parse, VerifyXML, instantiation).
    status: ok | error | n/a (never faked: n/a says why)."""
    t0 = time.perf_counter()
    why = btcpp_applicability(text, palette)
    if why is not None:
        return {"status": "n/a", "ok": None, "message": why, "seconds": round(time.perf_counter() - t0, 4)}
    try:
        import behaviortreepy as btpy
    except ImportError as e:
        return {"status": "n/a", "ok": None, "message": f"behaviortreepy not available: {e}", "seconds": 0.0}
    f = btpy.BehaviorTreeFactory()
    for m in palette.user.values():
        if m.category == "Action":
            f.register_simple_action(m.name, lambda node: btpy.NodeStatus.SUCCESS)
        elif m.category == "Condition":
            f.register_simple_condition(m.name, lambda node: btpy.NodeStatus.SUCCESS)
    try:
        f.create_tree_from_text(text)
    except Exception as e:  # BT.CPP's RuntimeError / LogicError, as raised through the bindings
        return {"status": "error", "ok": False, "message": str(e)[:500], "seconds": round(time.perf_counter() - t0, 4)}
    return {"status": "ok", "ok": True, "message": "", "seconds": round(time.perf_counter() - t0, 4)}


def summarize_simulation(rep) -> dict:
    """The parts of a SimulationReport a cell keeps (the whole report is written beside when asked)."""
    d = rep.to_dict()
    return {
        "passed": bool(d["passed"]), "verdict": d["verdict"], "reason": d["reason"], "invalid": bool(d["invalid"]),
        "seeds": [{"seed": s["seed"], "passed": s["passed"], "reason": s["reason"], "sim_time_s": s["sim_time_s"],
                   "wall_time_s": s["wall_time_s"], "ticks": s["ticks"], "error": s["error"]} for s in d["seeds"]],
        "seeds_passed": sum(1 for s in d["seeds"] if s["passed"]), "seeds_run": len(d["seeds"]),
        "failed_nodes": d["failed_nodes"][:10],
    }


def judge_simulation(text: str, task_id: str, seeds: list[int] | None, cancel=None, time_budget_s=None) -> dict:
    t0 = time.perf_counter()
    rep = simulate(text, task_id, seeds=seeds, cancel=cancel, time_budget_s=time_budget_s)
    out = summarize_simulation(rep)
    out["seconds"] = round(time.perf_counter() - t0, 3)
    return out
