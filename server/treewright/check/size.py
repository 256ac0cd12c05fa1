"""BT304: a tree that expands to more nodes than can be instantiated.

Every <SubTree> call instantiates its own copy of the called tree, so a small file can describe an
enormous tree: 30 trees that each call the next twice are 3 KB of XML and 2^30 nodes. BehaviorTree.CPP
would try to build them all (gigabytes, minutes); Treewright's simulator refuses to (see
treewright.sim.engine.executor), and the checker says so at load, with the calls that multiply.
"""
from __future__ import annotations

from lxml import etree

from .context import CheckContext
from .diagnostic import Severity

#: the most nodes one instantiated tree may have (SubTree copies included)
MAX_TREE_NODES = 100_000


def tree_shape(tree_el) -> tuple[int, list[str]]:
    """(nodes in the tree itself, the SubTree IDs it calls, once per call)."""
    n = -1  # the <BehaviorTree> element is not a node
    calls = []
    for el in tree_el.iter(etree.Element):
        n += 1
        if el.tag == "SubTree":
            sid = el.get("ID")
            if sid:
                calls.append(sid)
    return max(n, 0), calls


class Sizes:
    """Instantiated node counts of the trees of one file (saturating just past `limit`), without
    recursion (a file may chain thousands of trees); cycles (BT301) and calls to trees the file does
    not hold count only the SubTree node itself."""

    def __init__(self, trees: dict, limit: int = MAX_TREE_NODES):
        self.trees = trees
        self.limit = limit
        self.cap = limit + 1
        self._shape: dict[str, tuple[int, list[str]]] = {}
        self.size: dict[str, int] = {}

    def shape(self, tid: str) -> tuple[int, list[str]]:
        s = self._shape.get(tid)
        if s is None:
            s = self._shape[tid] = tree_shape(self.trees[tid])
        return s

    def of(self, start: str) -> int:
        if start in self.size:
            return self.size[start]
        if start not in self.trees:
            return 0
        cap = self.cap
        acc = {start: self.shape(start)[0]}
        on_path = {start}
        stack = [(start, iter(self.shape(start)[1]))]
        while stack:
            t, it = stack[-1]
            c = next(it, None)
            if c is None:
                stack.pop()
                on_path.discard(t)
                self.size[t] = done = min(acc.pop(t), cap)
                if stack:
                    p = stack[-1][0]
                    acc[p] = min(acc[p] + done, cap)
                continue
            if c in self.size:
                acc[t] = min(acc[t] + self.size[c], cap)
            elif c in self.trees and c not in on_path:
                on_path.add(c)
                acc[c] = self.shape(c)[0]
                stack.append((c, iter(self.shape(c)[1])))
        return self.size[start]

    def of_element(self, tree_el) -> int:
        """The count for a <BehaviorTree> that is not in `trees` (a file's one tree without ID)."""
        n, calls = tree_shape(tree_el)
        for c in calls:
            n = min(n + self.of(c), self.cap)
        return n

    def too_big(self, tid: str) -> bool:
        return self.of(tid) > self.limit

    def explain(self, tid: str, steps: int = 4) -> str:
        """The calls that multiply: 'T0 calls T1 2 times, T1 calls T2 2 times, ...'."""
        parts = []
        seen = {tid}
        while len(parts) < steps:
            _n, calls = self.shape(tid) if tid in self.trees else (0, [])
            counts: dict[str, int] = {}
            for c in calls:
                if c in self.trees:
                    counts[c] = counts.get(c, 0) + 1
            if not counts:
                break
            best = max(counts, key=lambda c: (counts[c] * self.of(c), c))
            if best in seen:
                break
            parts.append(f"{tid} calls {best} {counts[best]} time{'s' if counts[best] != 1 else ''}")
            seen.add(best)
            tid = best
        else:
            parts.append("...")
        return ", ".join(parts)

    def message(self, tid: str, tree_el=None) -> str:
        shown = tid or "(the tree without ID)"
        why = self.explain(tid)
        if tree_el is not None and not why:  # a tree outside `trees`: say what it calls
            calls = [c for c in tree_shape(tree_el)[1] if c in self.trees]
            if calls:
                best = max(set(calls), key=lambda c: (calls.count(c) * self.of(c), c))
                n = calls.count(best)
                why = f"it calls {best} {n} time{'s' if n != 1 else ''}, " + self.explain(best)
        return (f"Tree {shown} expands to more than {self.limit:,} nodes when instantiated: every <SubTree> call "
                f"builds its own copy of the tree it calls" + (f" ({why})" if why else "") + ". "
                "BehaviorTree.CPP would try to build them all, and Treewright's simulator refuses trees that big. "
                "Call fewer SubTrees, or repeat one call in a loop (Repeat, RetryUntilSuccessful).")


def check_size(ctx: CheckContext, limit: int = MAX_TREE_NODES) -> None:
    """BT304, on the ID of the main tree (or, without one, of each too-big tree no other too-big tree calls)."""
    doc = ctx.doc
    if not doc.trees:
        return
    sizes = Sizes(doc.trees, limit)
    main = doc.main_tree_id
    if main == "" and len(doc.tree_elements) == 1 and "" not in doc.trees:  # one tree, no ID
        el = doc.tree_elements[0]
        if sizes.of_element(el) > limit:
            ctx.report("BT304", Severity.ERROR, sizes.message("", el), ctx.name_span(el))
        return
    if main is not None and main in doc.trees:
        report = [main] if sizes.too_big(main) else []
    else:
        big = [t for t in doc.trees if sizes.too_big(t)]
        called = {c for t in big for c in sizes.shape(t)[1]}
        report = [t for t in big if t not in called]
    for tid in report:
        el = doc.trees[tid]
        ctx.report("BT304", Severity.ERROR, sizes.message(tid), ctx.attr_value_span(el, "ID"))
