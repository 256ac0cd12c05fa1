"""Rebuild this corpus from git mirrors of BehaviorTree.CPP and navigation2 (a maintainer's tool: the
tests only read its output). Usage:

    python test/data/realworld/extract.py BTCPP_GIT_DIR NAV2_GIT_DIR

It reads each repository's HEAD with `git --git-dir=... show/ls-tree`, and writes under this folder:
- the XML trees: .xml files, and the raw string literals R"(...)" holding a whole <root>...</root> in
  examples and unit tests (one file per literal, named after its source and line);
- for each file using nodes that are not BT.CPP built-ins, a palette `<name>.palette.xml`: the node's
  kind from the C++ class it is registered with (else from its children in the XML), its ports from the
  attributes the XML gives it, typed when the source file declares that port name with one type
  (InputPort<T>("name"), OutputPort<T>, BidirectionalPort<T>);
- `expected.json`: for each file, the TEST that holds it and whether that test asserts a throw
  (EXPECT_THROW / ASSERT_THROW / EXPECT_ANY_THROW / ASSERT_ANY_THROW after the literal, in the same TEST);
  a verdict written there by hand ("override": {"verdict", "why"}: a test whose throw comes at tick time
  from the program's own code or runtime state) is kept when the corpus is rebuilt.
"""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path
from xml.sax.saxutils import quoteattr

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2] / "server"))

from treewright.bt.palette import builtins  # noqa: E402
from treewright.bt.parse import parse_xml  # noqa: E402

BUILTINS = set(builtins("4")) | {"SubTree", "SubTreePlus"}
EXPLICIT = {"Action", "Condition", "Control", "Decorator"}
RAW = re.compile(r'R"(?P<d>[^()\s]{0,16})\((?P<body>.*?)\)(?P=d)"', re.S)
TEST = re.compile(r"^\s*TEST(?:_F|_P)?\s*\(\s*(\w+)\s*,\s*(\w+)\s*\)", re.M)
THROW = re.compile(r"\b(?:EXPECT|ASSERT)_(?:ANY_)?THROW\s*\(")
PORT_DECL = re.compile(r"\b(InputPort|OutputPort|BidirectionalPort)\s*<\s*([^>()]+?(?:<[^<>]*>)?[^>()]*?)\s*>\s*\(\s*\"(\w+)\"")
REGISTER = re.compile(r"register(?:NodeType|Builder)\s*<\s*(\w+)\s*>\s*\(\s*\"(\w+)\"")
#: registerNodeType<Class<Arg>>("Name"): a class template registered with one argument
REGISTER_TEMPLATE = re.compile(r"register(?:NodeType|Builder)\s*<\s*(\w+)\s*<\s*(.+?)\s*>\s*>\s*\(\s*\"(\w+)\"", re.S)
TEMPLATE_CLASS = re.compile(r"template\s*<\s*(?:typename|class)\s+(\w+)\s*>\s*class\s+(\w+)")
REGISTER_SIMPLE = re.compile(r"registerSimple(Action|Condition|Decorator)\s*\(\s*\"(\w+)\"")
CLASS = re.compile(r"class\s+(\w+)\s*(?:final\s*)?:\s*public\s+(?:BT::)?(\w+)")
BASE_KIND = {"SyncActionNode": "Action", "StatefulActionNode": "Action", "ThreadedAction": "Action", "CoroActionNode": "Action",
             "ActionNodeBase": "Action", "ConditionNode": "Condition", "DecoratorNode": "Decorator",
             "ControlNode": "Control", "RosActionNode": "Action", "BtActionNode": "Action", "BtServiceNode": "Action",
             "BtCancelActionNode": "Action", "AsyncActionTest": "Action", "SimpleActionNode": "Action",
             "SimpleConditionNode": "Condition", "SimpleDecoratorNode": "Decorator"}


def git(git_dir: str, *args: str) -> str:
    return subprocess.run(["git", "--git-dir", git_dir, *args], check=True, capture_output=True, text=True).stdout


def list_files(git_dir: str) -> list[str]:
    return git(git_dir, "ls-tree", "-r", "--name-only", "HEAD").splitlines()


def joined_literals(src: str) -> str:
    """C++ joins adjacent string literals: InputPort<int>("valu"\n "e") declares "value" (t13_access_by_ref)."""
    return re.sub(r'(\w)"[ \t]*\n?[ \t]*"(\w)', r"\1\2", src)


def port_types(sources: list[str]) -> dict[str, str]:
    """port name -> type, when every declaration of that name in these sources agrees."""
    seen: dict[str, set] = {}
    for src in sources:
        for _kind, t, name in PORT_DECL.findall(src):
            seen.setdefault(name, set()).add(re.sub(r"\s+", " ", t.strip()))
    return {n: next(iter(ts)) for n, ts in seen.items() if len(ts) == 1}


def class_ports(sources: list[str]) -> dict[str, dict[str, str]]:
    """registered node name -> {port: type} from the providedPorts() of the class it is registered with
    (the text from `class X` to the next class)."""
    by_class: dict[str, dict[str, str]] = {}
    basic: dict[str, tuple] = {}  # Nav2's BtActionNode/BtServiceNode::providedBasicPorts
    for src in sources:
        for m in re.finditer(r"PortsList\s+providedBasicPorts\s*\(", src):
            for k, t, name in PORT_DECL.findall(src[m.end(): m.end() + 1500]):
                basic.setdefault(name, (k, re.sub(r"\s+", " ", t.strip())))
    for src in sources:
        starts = [(m.start(), m.group(1)) for m in CLASS.finditer(src)]
        for i, (at, cls) in enumerate(starts):
            end = starts[i + 1][0] if i + 1 < len(starts) else len(src)
            ports = {name: (k, re.sub(r"\s+", " ", t.strip())) for k, t, name in PORT_DECL.findall(src[at:end])}
            if ports and "providedBasicPorts(" in src[at:end]:
                ports = {**basic, **ports}
            if ports:
                by_class.setdefault(cls, ports)
    params = {cls: p for src in sources for p, cls in TEMPLATE_CLASS.findall(src)}
    out = {}
    for src in sources:
        for cls, reg in REGISTER.findall(src):
            if cls in by_class:
                out.setdefault(reg, by_class[cls])
        for cls, arg, reg in REGISTER_TEMPLATE.findall(src):  # the template's parameter is the argument
            if cls in by_class and cls in params:
                arg = re.sub(r"\s+", " ", arg.strip())
                out.setdefault(reg, {n: (k, re.sub(rf"\b{params[cls]}\b", arg, t)) for n, (k, t) in by_class[cls].items()})
    return out


def node_kinds(sources: list[str]) -> dict[str, str]:
    classes = {}
    for src in sources:
        for cls, base in CLASS.findall(src):
            classes[cls] = base
    out = {}
    for src in sources:
        for cls, reg in REGISTER.findall(src):
            base, seen = classes.get(cls), 0
            while base in classes and base not in BASE_KIND and seen < 5:
                base, seen = classes[base], seen + 1
            if base in BASE_KIND:
                out[reg] = BASE_KIND[base]
        for cls, _arg, reg in REGISTER_TEMPLATE.findall(src):
            base = classes.get(cls)
            if base in BASE_KIND:
                out.setdefault(reg, BASE_KIND[base])
        for kind, reg in REGISTER_SIMPLE.findall(src):
            out[reg] = kind
    return out


def custom_nodes(text: str, known: frozenset = frozenset()) -> dict[str, dict]:
    """node name -> {'children': max children seen, 'attrs': {name: first value}} for non-built-ins."""
    parsed = parse_xml(text)
    root = parsed.root
    if root is None:
        return {}
    trees = {t.get("ID") for t in root if isinstance(t.tag, str) and t.tag == "BehaviorTree"}
    out: dict[str, dict] = {}
    for t in root:
        if not isinstance(t.tag, str) or t.tag != "BehaviorTree":
            continue
        for el in t.iter():
            if not isinstance(el.tag, str) or el is t:
                continue
            name = el.get("ID") if el.tag in EXPLICIT else el.tag
            if not name or name in BUILTINS or name in known or name in trees or el.tag == "SubTree":
                continue
            d = out.setdefault(name, {"children": 0, "attrs": {}, "explicit": el.tag if el.tag in EXPLICIT else None})
            d["children"] = max(d["children"], sum(1 for c in el if isinstance(c.tag, str)))
            for k, v in el.attrib.items():
                if k in ("ID", "name") or k.startswith("_"):
                    continue
                d["attrs"].setdefault(k, v)
    return out


#: models written by hand, for nodes registered from templates the regular expressions cannot read
MANUAL_MODELS = {
    # examples/t18_waypoints.cpp: registerNodeType<LoopNode<Pose2D>>("LoopPose")
    "LoopPose": ('<Decorator ID="LoopPose"><inout_port name="queue"/><input_port name="if_empty" type="BT::NodeStatus"/>'
                 '<output_port name="value" type="Pose2D"/></Decorator>'),
}


def palette_xml(nodes: dict[str, dict], kinds: dict[str, str], types: dict[str, str],
                by_node: dict[str, dict[str, str]] | None = None) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<root BTCPP_format="4">', "  <TreeNodesModel>"]
    for name, d in sorted(nodes.items()):
        if name in MANUAL_MODELS:
            lines.append("    " + MANUAL_MODELS[name])
            continue
        declared = (by_node or {}).get(name)
        if declared:  # the ports of its C++ class, exactly: an attribute it lacks is BT.CPP's error too
            kind = kinds.get(name) or d["explicit"] or ("Action" if d["children"] == 0 else "Decorator" if d["children"] == 1 else "Control")
            lines.append(f"    <{kind} ID={quoteattr(name)}>")
            for port, (k, t) in declared.items():
                tag = {"InputPort": "input_port", "OutputPort": "output_port", "BidirectionalPort": "inout_port"}[k]
                lines.append(f"      <{tag} name={quoteattr(port)} type={quoteattr(t)}/>")
            lines.append(f"    </{kind}>")
            continue
        kind = kinds.get(name) or d["explicit"] or ("Action" if d["children"] == 0 else "Decorator" if d["children"] == 1 else "Control")
        lines.append(f"    <{kind} ID={quoteattr(name)}>")
        for port, value in d["attrs"].items():
            tag = "output_port" if port.startswith("out") or port.endswith("_out") else "input_port"
            decl = (by_node or {}).get(name, {}).get(port)
            t = decl[1] if decl else types.get(port)
            if decl:
                tag = {"InputPort": "input_port", "OutputPort": "output_port", "BidirectionalPort": "inout_port"}[decl[0]]
            if not decl and tag == "output_port" and not (value.startswith("{") and value.endswith("}")):
                tag = "input_port"
            attr = f" type={quoteattr(t)}" if t else ""
            lines.append(f"      <{tag} name={quoteattr(port)}{attr}/>")
        lines.append(f"    </{kind}>")
    lines += ["  </TreeNodesModel>", "</root>", ""]
    return "\n".join(lines)


VAR = re.compile(r"(\w+)\s*(?:\[\s*\])?\s*=\s*$")
CREATE = re.compile(r"createTree\w*\s*\(([^;]*)")
REGISTER_TEXT = re.compile(r"registerBehaviorTreeFrom\w*\s*\(([^;]*)")


def asserts_throw(src: str, start: int, scope: str, offset: int) -> bool:
    """Does the TEST assert that the tree of the literal starting at `start` (assigned to a variable) throws:
    an EXPECT/ASSERT_(ANY_)THROW naming the variable, or one around a tick of the tree made from it, or a
    try { createTree...(var); FAIL() } block?"""
    m = VAR.search(src[max(0, start - 200):start].rstrip())
    var = m.group(1) if m else None
    if var is None:
        return bool(THROW.search(scope))
    reassigned = re.search(rf"\b{var}\s*=\s*R\"", scope)
    scope = scope[: reassigned.start()] if reassigned else scope
    for t in THROW.finditer(scope):
        stmt = scope[t.start(): scope.find(";", t.end()) + 1 or len(scope)]
        if re.search(rf"\b{var}\b", stmt):
            return True
        if "tick" in stmt:
            made = [c.group(1) for c in CREATE.finditer(scope[: t.start()])]
            regs = [r.group(1) for r in REGISTER_TEXT.finditer(scope[: t.start()])]
            if made and (re.search(rf"\b{var}\b", made[-1]) or (regs and re.search(rf"\b{var}\b", regs[-1]))):
                return True
    for tr in re.finditer(r"\btry\s*\{", scope):
        block = scope[tr.end(): scope.find("catch", tr.end())]
        if re.search(rf"\b{var}\b", block) and "FAIL()" in block:
            return True
    return False


def enclosing_test(src: str, pos: int) -> tuple[str | None, str]:
    """(TEST name, the text of that TEST from the literal to the next TEST)."""
    best = None
    for m in TEST.finditer(src):
        if m.start() < pos:
            best = m
        else:
            nxt = m.start()
            break
    else:
        nxt = len(src)
    return (f"{best.group(1)}.{best.group(2)}" if best else None), src[pos:nxt]


def extract(git_dir: str, repo: str, commit: str, out_dir: Path, paths: list[str], raw_from: list[str],
            shared_sources: list[str], expected: dict, known: frozenset = frozenset()) -> None:
    shared = [git(git_dir, "show", f"HEAD:{p}") for p in shared_sources]
    for path in paths:
        text = git(git_dir, "show", f"HEAD:{path}")
        dest = out_dir / path
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_text(text)
        expected[str(dest.relative_to(HERE))] = {"origin": f"{repo}@{commit[:12]}:{path}", "test": None, "test_throws": False}
    for path in raw_from:
        src = git(git_dir, "show", f"HEAD:{path}")
        code = [joined_literals(c) for c in [src] + shared]
        kinds = node_kinds(code)
        types = port_types(code)
        by_node = class_ports(code)
        for m in RAW.finditer(src):
            body = m.group("body")
            if "<root" not in body or "</root>" not in body:
                continue
            line = src.count("\n", 0, m.start()) + 1
            stem = path.replace("/", "__").rsplit(".", 1)[0]
            dest = out_dir / f"{stem}__L{line}.xml"
            dest.parent.mkdir(parents=True, exist_ok=True)
            xml = body.strip("\n") + "\n"
            dest.write_text(xml)
            test, rest = enclosing_test(src, m.end())
            rel = str(dest.relative_to(HERE))
            expected[rel] = {"origin": f"{repo}@{commit[:12]}:{path}:{line}", "test": test,
                             "test_throws": asserts_throw(src, m.start(), rest, m.end()) if test else False}
            nodes = custom_nodes(xml, known)
            # a node the program registers: its name is a string of the C++ (outside the XML literals), else
            # it is unknown to BT.CPP too (gtest_factory's NonExistentNodeType) and gets no model
            code = RAW.sub('""', src) + "".join(shared)
            prefixes = set(re.findall(r'RegisterTestTick\s*\(\s*\w+\s*,\s*"(\w+)"', code))  # TestA, TestB, ...
            nodes = {n: d for n, d in nodes.items() if f'"{n}"' in code or n in MANUAL_MODELS or not path.startswith("tests/")
                     or any(n[:-1] == p and n[-1].isupper() for p in prefixes)}
            if nodes:
                (dest.with_suffix(".palette.xml")).write_text(palette_xml(nodes, kinds, types, by_node))


def main(btcpp: str, nav2: str) -> None:
    expected: dict = {}
    c1 = git(btcpp, "rev-parse", "HEAD").strip()
    c2 = git(nav2, "rev-parse", "HEAD").strip()
    f1 = list_files(btcpp)
    extract(btcpp, "BehaviorTree/BehaviorTree.CPP", c1, HERE / "btcpp",
            [p for p in f1 if p.endswith(".xml") and (p.startswith("examples/") or p.startswith("tests/trees/"))],
            [p for p in f1 if re.match(r"(examples|tests)/[^/]+\.cpp$", p)],
            [p for p in f1 if re.match(r"(sample_nodes|tests/include|examples)/.*\.h(pp)?$", p)
             or re.match(r"sample_nodes/.*\.cpp$", p)], expected)
    f2 = list_files(nav2)
    shipped = [p for p in f2 if re.match(r"nav2_bt_navigator/behavior_trees/.*\.xml$", p)
               or re.match(r"nav2_docking/opennav_docking_bt/behavior_trees/.*\.xml$", p)]
    nav2_palette = git(nav2, "show", "HEAD:nav2_behavior_tree/nav2_tree_nodes.xml")
    known = frozenset(re.findall(r'<(?:Action|Condition|Control|Decorator)\s+ID="(\w+)"', nav2_palette))
    extract(nav2, "ros-navigation/navigation2", c2, HERE / "nav2", shipped + ["nav2_behavior_tree/nav2_tree_nodes.xml"],
            [p for p in f2 if re.match(r"(nav2_behavior_tree/test|nav2_docking/opennav_docking_bt/test)/.*\.cpp$", p)],
            ["nav2_behavior_tree/include/nav2_behavior_tree/bt_action_node.hpp",
             "nav2_behavior_tree/include/nav2_behavior_tree/bt_service_node.hpp"], expected, known)
    old = HERE / "expected.json"
    if old.is_file():  # the verdicts recorded by hand ("override", with the reason) stay
        for rel, e in json.loads(old.read_text())["files"].items():
            if "override" in e and rel in expected:
                expected[rel]["override"] = e["override"]
    (HERE / "expected.json").write_text(json.dumps({"commits": {"BehaviorTree/BehaviorTree.CPP": c1, "ros-navigation/navigation2": c2},
                                                    "files": dict(sorted(expected.items()))}, indent=1) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
