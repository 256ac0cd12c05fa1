"""The real-world corpus (test/data/realworld): Treewright's verdict and BehaviorTree.CPP's on each file.

A file's truth is, in order: a verdict recorded in expected.json with its reason ("override"); "error"
when the BehaviorTree.CPP 4.10 unit test holding the tree asserts a throw; else what the real BT.CPP
(behaviortreepy, 4.8) says when it registers the file (and the trees its test registers beside it) and
creates each top tree, except where 4.8 lacks what 4.10 has (TryCatch). behaviortreepy's Python nodes
have no ports, so BT.CPP sees a copy of the file whose custom nodes (those of its palette) keep no
ports, and whose custom controls are Sequences; Treewright sees the file itself, with its palette.

Run as a script for the table of docs/corpus-findings.md:
    .venv/bin/python test/core/realworld_corpus.py
"""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tempfile
import traceback
from collections import Counter
from functools import lru_cache
from pathlib import Path

import behaviortreepy as btpy

from treewright.bt.palette import Palette, load_palette_file, models_from_tree_nodes_model
from treewright.bt.parse import parse_xml
from treewright.bt.project import Project
from treewright.bt.text import TextEdit, apply_edits
from treewright.check import Severity, check_text

HERE = Path(__file__).resolve().parents[1] / "data" / "realworld"
NAV2_PALETTE = HERE / "nav2" / "nav2_behavior_tree" / "nav2_tree_nodes.xml"
NAV2_SHIPPED = HERE / "nav2" / "nav2_bt_navigator" / "behavior_trees"
EXPECTED = json.loads((HERE / "expected.json").read_text())
#: what BT.CPP 4.8 refuses and 4.10 accepts (behaviortreepy is 4.8): its message
NEWER_THAN_48 = [re.compile(r"Node not recognized: TryCatch")]


def corpus_files() -> list[str]:
    """Every tree file of the corpus (relative to HERE), palettes and the Nav2 palette left out."""
    return [f for f in EXPECTED["files"] if not f.endswith(".palette.xml") and Path(HERE / f) != NAV2_PALETTE]


def palette_files(rel: str) -> list[Path]:
    own = (HERE / rel).with_suffix(".palette.xml")
    files = [own] if own.is_file() else []
    if rel.startswith("nav2/"):
        files.insert(0, NAV2_PALETTE)
    return files


@lru_cache(maxsize=None)
def palette_for(rel: str) -> Palette:
    models = []
    for f in palette_files(rel):
        models.extend(load_palette_file(f))
    return Palette("4", models)


def _source(entry: dict) -> str:
    """The source file a corpus file comes from (a .cpp for a literal, the .xml itself otherwise)."""
    origin = entry["origin"]
    return origin.rsplit(":", 1)[0] if re.search(r"\.(cpp|hpp|h):\d+$", origin) else origin


def siblings(rel: str) -> list[str]:
    """The files a program registers beside this one: the other trees of the same unit test (or of the
    same example program), or the other .xml files of the same folder (as Nav2's bt_search_directories)."""
    entry = EXPECTED["files"][rel]
    src = _source(entry)
    if src.endswith((".cpp", ".hpp", ".h")):
        return [f for f, e in EXPECTED["files"].items() if f != rel and e.get("test") == entry.get("test")
                and _source(e) == src and not f.endswith(".palette.xml")]
    folder = (HERE / rel).parent
    return [f for f in corpus_files() if f != rel and (HERE / f).parent == folder and _source(EXPECTED["files"][f]).endswith(".xml")]


def treewright_verdict(rel: str) -> tuple[bool, list]:
    """(has errors, diagnostics) in the project of the file's siblings."""
    path = HERE / rel
    project = Project.from_files([str(HERE / s) for s in siblings(rel)] + [str(path)]).without(str(path))
    _doc, diags = check_text(path.read_text(), palette_for(rel), path=str(path), project=project)
    return any(d.severity == Severity.ERROR for d in diags), diags


def btcpp_text(rel: str) -> str:
    """The file as behaviortreepy can judge it: custom nodes without ports, custom controls as Sequences."""
    text = (HERE / rel).read_text()
    pal = palette_for(rel)
    custom = {n: m for n, m in pal.user.items() if not (n in pal.nodes and pal.nodes[n].builtin)}
    if not custom:
        return text
    parsed = parse_xml(text)
    if parsed.root is None:
        return text
    edits = []
    for i, el in enumerate(parsed.elements):
        if not isinstance(el.tag, str) or el.getparent() is None or el.tag in ("BehaviorTree", "TreeNodesModel", "include"):
            continue
        if any(a.tag == "TreeNodesModel" for a in el.iterancestors()):
            continue
        explicit = el.tag in ("Action", "Condition", "Control", "Decorator")
        ntype = el.get("ID") if explicit else el.tag
        m = custom.get(ntype)
        if m is None:
            continue
        parsed.hint(el, i)
        pos = parsed.pos(el)
        if pos is None:
            continue
        for a in pos.attrs:
            if a.name in ("name", "ID") or a.name.startswith("_"):
                continue
            edits.append(TextEdit(a.span.start, a.span.end, ""))
        if m.category == "Control":
            if explicit:
                idp = pos.attr("ID")
                edits.append(TextEdit(idp.value_span.start, idp.value_span.end, "Sequence"))
            else:
                edits.append(TextEdit(pos.name_span.start, pos.name_span.end, "Sequence"))
                if pos.end_tag:
                    s = pos.end_tag.start + 2
                    edits.append(TextEdit(s, s + len(el.tag), "Sequence"))
    return apply_edits(text, edits)


def _document_models(rels: list[str]) -> list:
    """The models the files' own <TreeNodesModel> declare: Treewright takes them as registered nodes, so
    BT.CPP gets them registered too (the program that loads such a file registers them)."""
    out = []
    for r in rels:
        parsed = parse_xml((HERE / r).read_text())
        if parsed.root is not None:
            for t in parsed.root:
                if isinstance(t.tag, str) and t.tag == "TreeNodesModel":
                    out.extend(models_from_tree_nodes_model(t, "document"))
    return out


def _factory(rel: str):
    f = btpy.BehaviorTreeFactory()
    ok = lambda *a: btpy.NodeStatus.SUCCESS  # noqa: E731
    models = dict(palette_for(rel).user)
    for s in siblings(rel):  # the program registers the nodes of every tree it loads
        for name, m in palette_for(s).user.items():
            models.setdefault(name, m)
    for m in _document_models([rel] + siblings(rel)):
        models.setdefault(m.name, m)
    for name, m in models.items():
        if m.builtin or name in Palette("4").nodes:
            continue
        if m.category == "Condition":
            f.register_simple_condition(name, ok)
        elif m.category == "Decorator":
            f.register_simple_decorator(name, ok)
        elif m.category == "Action":
            f.register_simple_action(name, ok)
    return f


def btcpp_verdict(rel: str) -> str | None:
    """None when BT.CPP 4.8 registers the file (after its siblings) and creates every top tree; else its message."""
    f = _factory(rel)
    for s in siblings(rel):
        try:
            f.register_behavior_tree_from_text(btcpp_text(s))
        except Exception:  # a sibling BT.CPP refuses is that sibling's verdict
            pass
    text = btcpp_text(rel)
    if "<include" in text and text == (HERE / rel).read_text():  # includes are read relative to the file
        try:
            f.create_tree_from_file(str(HERE / rel))
        except Exception as e:
            return str(e)
        return None
    try:
        f.register_behavior_tree_from_text(text)
    except Exception as e:
        return str(e)
    parsed = parse_xml(text)
    root = parsed.root
    main = root.get("main_tree_to_execute") if root is not None else None
    trees = [t.get("ID") or "" for t in root if isinstance(t.tag, str) and t.tag == "BehaviorTree"] if root is not None else []
    called = {s.get("ID") for t in (root if root is not None else []) if isinstance(t.tag, str) for s in t.iter("SubTree")}
    ids = [main] if main else [t for t in trees if t not in called] or trees
    registered = list(f.registered_behavior_trees())
    for tid in ids:
        if tid not in registered and len(trees) == 1 and registered:
            tid = registered[-1]  # a single tree without ID: BT.CPP names it itself
        try:
            _KEEP.append((f, f.create_tree(tid)))
        except Exception as e:
            return str(e)
    return None


#: the trees the oracle made, never destroyed: BT.CPP's ~Tree halts every node and runs its _onHalted
#: script, and a script that throws there ("The blackboard entry [B] doesn't exist, yet" for
#: _onHalted="B=69" on a tree never ticked) ends the process in std::terminate, after createTree
#: succeeded; that is no verdict on the file, so the child leaves with os._exit
_KEEP: list = []


def btcpp_verdicts(rels: list[str], timeout: float = 600.0) -> dict[str, str | None]:
    """btcpp_verdict for each file, in a child process: BT.CPP may abort the process (an exception
    thrown where none may be, std::terminate), and then that file's verdict is the abort, and the child
    starts again with the next file."""
    out: dict[str, str | None] = {}
    todo = list(rels)
    with tempfile.TemporaryDirectory() as tmp:
        while todo:
            res = Path(tmp) / "verdicts.jsonl"
            res.write_text("")
            subprocess.run([sys.executable, __file__, "--oracle", str(res)], input="\n".join(todo), text=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=timeout, check=False)
            started = None
            for line in res.read_text().splitlines():
                d = json.loads(line)
                if "start" in d:
                    started = d["start"]
                else:
                    out[d["rel"]] = d["msg"]
                    started = None
            if started is not None:  # the child died on this file
                out[started] = "BT.CPP aborted the process (std::terminate) on this file"
            todo = [r for r in todo if r not in out]
            if started is None and todo:  # died between files: never loop forever
                for r in todo:
                    out[r] = "BT.CPP's process ended before judging this file"
                todo = []
    return out


def _oracle_main(result_path: str) -> None:
    with open(result_path, "a") as res:
        for rel in sys.stdin.read().split("\n"):
            if not rel:
                continue
            res.write(json.dumps({"start": rel}) + "\n")
            res.flush()
            try:
                msg = btcpp_verdict(rel)
            except Exception as e:  # noqa: BLE001 (the verdict is the exception)
                msg = f"{type(e).__name__}: {e}"
            res.write(json.dumps({"rel": rel, "msg": msg}) + "\n")
            res.flush()
    os._exit(0)  # no destructor runs (see _KEEP)


def truth(rel: str, msg: str | None) -> tuple[bool, str]:
    """(BT.CPP refuses the file, where that verdict comes from), given BT.CPP 4.8's own verdict msg."""
    entry = EXPECTED["files"][rel]
    if "override" in entry:
        return entry["override"]["verdict"] == "error", "override: " + entry["override"]["why"]
    if entry.get("test_throws"):
        return True, f"the BT.CPP 4.10 unit test {entry['test']} asserts a throw"
    if msg is not None and any(p.search(msg) for p in NEWER_THAN_48):
        return False, f"BT.CPP 4.10 accepts it (4.8 said: {msg.splitlines()[0]})"
    return msg is not None, ("BT.CPP 4.8: " + msg.splitlines()[0]) if msg else "BT.CPP 4.8 loads it"


def run() -> dict:
    """Every file's verdicts: {rel: (treewright refuses, btcpp refuses, why, codes)}; tracebacks kept."""
    out, crashes = {}, {}
    rels = corpus_files()
    btcpp = btcpp_verdicts(rels)
    for rel in rels:
        try:
            ours, diags = treewright_verdict(rel)
        except Exception:  # the assertion is that this never happens
            crashes[rel] = traceback.format_exc()
            continue
        theirs, why = truth(rel, btcpp[rel])
        out[rel] = (ours, theirs, why, sorted({d.code for d in diags if d.severity == Severity.ERROR}))
    return {"files": out, "crashes": crashes}


if __name__ == "__main__" and sys.argv[1:2] == ["--oracle"]:
    _oracle_main(sys.argv[2])
elif __name__ == "__main__":
    res = run()
    files = res["files"]
    agree = sum(o == t for o, t, _w, _c in files.values())
    print(f"{agree}/{len(files)} files agree ({100 * agree / max(len(files), 1):.1f} %), {len(res['crashes'])} tracebacks")
    for rel, (o, t, why, codes) in sorted(files.items()):
        if o != t or "-v" in sys.argv:
            print(f"{'AGREE' if o == t else 'DIFF '} ours={'error' if o else 'ok':5} btcpp={'error' if t else 'ok':5} {rel}  {codes}  [{why}]")
    print(Counter(c for o, t, _w, cs in files.values() if o and not t for c in cs))
