"""Putting command results into a document: a generated tree, and simulation findings on nodes."""
from __future__ import annotations

import re
from typing import Any

from ..bt.scan import scan_tags


def _indent_of_line(text: str, offset: int) -> str:
    start = text.rfind("\n", 0, offset) + 1
    m = re.match(r"[ \t]*", text[start:])
    return m.group() if m else ""


def _reindent(block: str, indent: str) -> str:
    lines = block.strip("\n").splitlines()
    # drop the common indentation of all lines after the first (the first starts at its tag)
    rest = [ln for ln in lines[1:] if ln.strip()]
    common = min((len(ln) - len(ln.lstrip()) for ln in rest), default=0)
    lead = len(lines[0]) - len(lines[0].lstrip())
    common = min(common, lead) if rest else lead
    return "\n".join(indent + ln[common:] if ln.strip() else "" for ln in lines) + "\n"


def insertion(text: str, offset: int, generated: str) -> str:
    """The text with a generated document's trees inserted at offset.

    A file that has no <root> yet receives the whole generated document; a file with a <root>
    receives the generated <BehaviorTree> (and <TreeNodesModel>) elements inside its root: at
    offset when that lies in the root's content, else right after the root's start tag."""
    gen = re.sub(r"^\s*<\?xml[^>]*\?>\s*", "", generated.strip())
    tags = scan_tags(text)
    root = next((t for t in tags if t.name == "root" and t.parent is None), None)
    offset = max(0, min(offset, len(text)))
    if root is None or root.self_closing:
        block = gen.rstrip() + "\n"
        if offset > 0 and not text[:offset].endswith("\n"):
            block = "\n" + block
        return text[:offset] + block + text[offset:]
    gtags = scan_tags(gen)
    def whole(t) -> str:  # an element's text; an unclosed one runs to the end (less a final </root>)
        if t.self_closing or t.end_tag is not None:
            return gen[t.start:t.end]
        return re.sub(r"\s*</root>\s*$", "", gen[t.start:])

    parts = [whole(t) for t in gtags
             if t.name in ("BehaviorTree", "TreeNodesModel") and t.parent is not None and gtags[t.parent].name == "root"]
    if not parts:
        parts = [whole(t) for t in gtags if t.name == "BehaviorTree"] or [gen]
    content_end = root.end_tag.start if root.end_tag else len(text)
    if not (root.start_tag_end <= offset <= content_end):
        nl = text.find("\n", root.start_tag_end)
        offset = root.start_tag_end if nl < 0 or nl >= content_end else nl + 1
    indent = _indent_of_line(text, offset) if text[text.rfind("\n", 0, offset) + 1:offset].strip() == "" else ""
    if not indent:
        indent = _indent_of_line(text, root.start) + "  "
    block = "".join(_reindent(p, indent) for p in parts)
    if offset > 0 and text[offset - 1] != "\n":
        block = "\n" + block
    line_start = text.rfind("\n", 0, offset) + 1
    if text[line_start:offset].strip() == "" and offset > line_start:
        offset = line_start  # replace the blank indentation we are standing on
    return text[:offset] + block + text[offset:]


_STATUS_KEYS = ("status", "result", "state", "verdict")


def _walk(obj: Any, seed: Any, out: list) -> None:
    if isinstance(obj, dict):
        s = obj.get("seed", seed)
        line = obj.get("line")
        status = next((str(obj[k]) for k in _STATUS_KEYS if isinstance(obj.get(k), str)), "")
        if isinstance(line, int) and status.upper() in ("FAILURE", "FAILED", "FAIL"):
            out.append((s, line, obj))
        for v in obj.values():
            if isinstance(v, (dict, list)):
                _walk(v, s, out)
    elif isinstance(obj, list):
        for v in obj:
            _walk(v, seed, out)


def failed_node_spans(text: str, report: dict) -> list[tuple[int, int, str]]:
    """(start, end, message) for every node a simulation report says failed (1-based "line" fields)."""
    found: list = []
    if isinstance(report.get("failed_nodes"), list):  # the simulator's editor-facing list: {line, node, reason, seed}
        found = [(d.get("seed"), d.get("line"), {**d, "status": "FAILURE"}) for d in report["failed_nodes"]
                 if isinstance(d, dict) and isinstance(d.get("line"), int)]
    else:
        _walk(report, None, found)
    if not found:
        return []
    tags = scan_tags(text)
    line_starts = [0] + [m.end() for m in re.finditer("\n", text)]
    by_line: dict[int, list[str]] = {}
    for seed, line, d in found:
        node = d.get("node") or d.get("name") or d.get("type") or "node"
        why = d.get("reason") or d.get("message") or ""
        msg = f"Simulation{f' (seed {seed})' if seed is not None else ''}: {node} returned FAILURE" + (f": {why}" if why else "")
        by_line.setdefault(line, [])
        if msg not in by_line[line]:
            by_line[line].append(msg)
    out = []
    for line, msgs in sorted(by_line.items()):
        if not 1 <= line <= len(line_starts):
            continue
        ls = line_starts[line - 1]
        le = line_starts[line] if line < len(line_starts) else len(text)
        tag = next((t for t in tags if ls <= t.start < le), None)
        s, e = (tag.name_span.start, tag.name_span.end) if tag else (ls, max(ls, le - 1))
        out.append((s, e, "\n".join(msgs[:5])))
    return out
