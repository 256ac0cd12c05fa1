"""A failing tree edited by the simulator's verdict, for the search: reordered by its order hint, or
trimmed by its surplus hint.

When a task's rule finds the robot did two things in the wrong order, its verdict names the two leaves
(rules.Verdict.order: the executor paths of the leaf that must act first and of the leaf that acted before
it). ``reorder(text, hint)`` finds their nearest common ancestor; where that is a control whose children
run in document order (bt.palette.IN_ORDER_CONTROLS), it moves the child holding the late leaf to just
before the child holding the early one, as a minimal text edit (bt.edits.move_before: the rest of the
file, comments and layout stay). The search (gen/api.py) simulates the edited tree and repeats while the
verdict still names a wrong order. None where the hint cannot be applied: a path that does not resolve,
leaves under different SubTree instances, an ancestor with positional children (IfThenElse, Parallel).

When the job was done but the tree did not end (a second wait loop after the last button, so it runs until
the time budget), the verdict names the leaves that acted only afterwards (rules.Verdict.surplus);
``trim`` removes the branch they sit in, where that branch is a sequence's child that did no part of the job.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from ..bt.document import element_children, node_type
from ..bt.edits import move_before, remove_element
from ..bt.palette import IN_ORDER_CONTROLS, SEQUENCE_CONTROLS
from ..bt.parse import parse_xml
from ..bt.text import apply_edits

_SEG = re.compile(r"^(?P<type>[^\[\]/]+)\[(?P<i>\d+)\]$")


@dataclass
class Reordered:
    text: str
    moved: str  # the moved child's start tag, as written
    before: str  # the sibling it now precedes
    parent: str  # the control they sit in

    def describe(self) -> str:
        return f"moved {self.moved} before {self.before}"


def _trees(root) -> dict[str, object]:
    out = {}
    for el in element_children(root):
        if el.tag == "BehaviorTree":
            out[el.get("ID") or "BehaviorTree"] = el
    return out


def _walk(root, path: str) -> list | None:
    """The elements along an executor path ("MainTree/Sequence[0]/MoveTo[2]", through SubTree instances as
    ".../SubTree[1]/Sub/Sequence[0]/..."): one entry per segment, a tree's <BehaviorTree> for a tree ID."""
    trees = _trees(root)
    segs = path.split("/")
    if not segs or segs[0] not in trees:
        return None
    out = [trees[segs[0]]]
    cur = trees[segs[0]]
    for seg in segs[1:]:
        m = _SEG.match(seg)
        if m is None:  # a SubTree's tree ID: its definition
            if seg not in trees or out[-1].tag != "SubTree":
                return None
            cur = trees[seg]
            out.append(cur)
            continue
        kids = element_children(cur)
        i = int(m.group("i"))
        if i >= len(kids) or node_type(kids[i]) != m.group("type"):
            return None
        cur = kids[i]
        out.append(cur)
    return out


def _tag(parsed, el) -> str:
    p = parsed.pos(el)
    return parsed.text[p.start:p.start_tag_end] if p is not None else f"<{el.tag}>"


def reorder(text: str, hint: dict | None) -> Reordered | None:
    """The tree with the late leaf's branch moved before the early one's (see the module doc), or None."""
    if not hint or not hint.get("first") or not hint.get("then"):
        return None
    parsed = parse_xml(text)
    if parsed.root is None or parsed.problem is not None:
        return None
    first, then = _walk(parsed.root, hint["first"]), _walk(parsed.root, hint["then"])
    if first is None or then is None:
        return None
    c = 0
    while c < min(len(first), len(then)) and first[c] is then[c]:
        c += 1
    if c == 0 or c >= min(len(first), len(then)):
        return None  # different trees, or one leaf inside the other
    parent, a, b = first[c - 1], first[c], then[c]
    if parent.tag == "BehaviorTree" or node_type(parent) not in IN_ORDER_CONTROLS:
        return None
    kids = element_children(parent)
    if kids.index(a) < kids.index(b):
        return None  # already in that order: the hint is not about these positions
    new = apply_edits(text, move_before(parsed, a, b))
    return Reordered(new, _tag(parsed, a), _tag(parsed, b), node_type(parent))


@dataclass
class Trimmed:
    text: str
    removed: str  # the removed branch's start tag, as written
    parent: str

    def describe(self) -> str:
        return f"removed {self.removed} (it acted only after the job was done)"


def trim(text: str, hint: dict | None) -> Trimmed | None:
    """The tree without the branch that acted only after the job was done (rules.Verdict.surplus): from the
    first leaf in ``hint["after"]``, the highest ancestor that sits in a sequence (bt.palette.SEQUENCE_CONTROLS: a sequence's child can go without changing what the others do) and holds no leaf of
    ``hint["needed"]``, removed as a minimal text edit. None where no such branch exists (the leaf shares
    its branch with the job, or is a sequence's only child)."""
    if not hint or not hint.get("after"):
        return None
    parsed = parse_xml(text)
    if parsed.root is None or parsed.problem is not None:
        return None
    path = hint["after"][0]
    chain = _walk(parsed.root, path)
    if chain is None:
        return None
    segs = path.split("/")
    needed = list(hint.get("needed") or [])
    best = None
    for i in range(len(chain) - 1, 0, -1):
        el, parent = chain[i], chain[i - 1]
        prefix = "/".join(segs[: i + 1])
        if any(n == prefix or n.startswith(prefix + "/") for n in needed):
            break  # this branch also did part of the job
        if parent.tag != "BehaviorTree" and node_type(parent) in SEQUENCE_CONTROLS and len(element_children(parent)) > 1:
            best = (el, parent)
    if best is None:
        return None
    el, parent = best
    new = apply_edits(text, [remove_element(parsed, el)])
    return Trimmed(new, _tag(parsed, el), node_type(parent))


def edit_by_verdict(text: str, seed: dict | None):
    """One edit for a failing seed's verdict (its "order" or "surplus" hint): a Reordered, a Trimmed, or None."""
    if not seed:
        return None
    if seed.get("order"):
        return reorder(text, seed["order"])
    if seed.get("surplus"):
        return trim(text, seed["surplus"])
    return None
