"""Where BehaviorTree.CPP judges a tree (load, instantiation, first ticks), Treewright reports the same at load.

behaviortreepy is the real BT.CPP 4 built as a Python module; nodes registered from
Python have no ports, so the random trees here use port-less custom leaves and
built-ins (whose ports BT.CPP knows). Every node is reached by the ticks (leaves
succeed, controls are sequence-like), so tick-time checks fire in BT.CPP too.
"""
import random

import behaviortreepy as btpy
import pytest

from treewright.bt.palette import NodeModel, Palette
from treewright.check import Severity, check_text

LEAVES = ["Ok", "Done"]
PALETTE = Palette("4", [NodeModel(n, "Action") for n in LEAVES])

# (name, children range, attributes): nodes that tick every child when children succeed
CONTROLS = [("Sequence", {}), ("SequenceWithMemory", {}), ("ReactiveSequence", {}), ("Parallel", {"success_count": "-1"}), ("ParallelAll", {})]
DECORATORS = [("ForceSuccess", {}), ("Repeat", {"num_cycles": "1"}), ("RetryUntilSuccessful", {"num_attempts": "2"}), ("Timeout", {"msec": "10000"}), ("RunOnce", {})]


def build(rnd: random.Random, depth: int) -> str:
    r = rnd.random()
    if depth == 0 or r < 0.3:
        return f"<{rnd.choice(LEAVES + ['AlwaysSuccess'])}/>"
    if r < 0.55:
        name, attrs = rnd.choice(DECORATORS)
        return f"<{name}{_a(attrs)}>{build(rnd, depth - 1)}</{name}>"
    if r < 0.62:
        return f"<IfThenElse><AlwaysSuccess/>{build(rnd, depth - 1)}<AlwaysSuccess/></IfThenElse>"
    name, attrs = rnd.choice(CONTROLS)
    kids = "".join(build(rnd, depth - 1) for _ in range(rnd.randint(1, 3)))
    return f"<{name}{_a(attrs)}>{kids}</{name}>"


def _a(attrs):
    return "".join(f' {k}="{v}"' for k, v in attrs.items())


MUTATIONS = [
    lambda s, r: s,  # unchanged: both must accept
    lambda s, r: s.replace("<Ok/>", "<Teleport/>", 1),  # unknown node
    lambda s, r: s.replace("<ForceSuccess>", "<ForceSuccess><Ok/>", 1),  # decorator with 2 children
    lambda s, r: s.replace("<Done/>", "<Done><Ok/></Done>", 1),  # leaf with a child
    lambda s, r: s.replace('<Repeat num_cycles="1">', '<Repeat num_cycles="one">', 1),  # bad literal
    lambda s, r: s.replace('<RetryUntilSuccessful num_attempts="2">', "<RetryUntilSuccessful>", 1),  # missing required port
    lambda s, r: s.replace('<Parallel success_count="-1">', '<Parallel success_count="9">', 1),  # unreachable threshold
    lambda s, r: s.replace("<IfThenElse><AlwaysSuccess/>", "<IfThenElse>", 1).replace("<AlwaysSuccess/></IfThenElse>", "</IfThenElse>", 1),
    lambda s, r: s.replace("<Timeout", '<Timeout speed="2"', 1),  # undeclared port
    lambda s, r: s.replace("<Sequence>", "<Sequence></Sequence><Sequence>", 1),  # empty control... sibling
]


def btcpp_verdict(xml: str) -> str | None:
    f = btpy.BehaviorTreeFactory()
    for n in LEAVES:
        f.register_simple_action(n, lambda node: btpy.NodeStatus.SUCCESS)
    try:
        tree = f.create_tree_from_text(xml)
        for _ in range(3):
            tree.tick_once()
    except Exception as e:  # BT.CPP's RuntimeError / LogicError
        return str(e)
    return None


def test_agreement_with_btcpp_on_random_portless_trees():
    rnd = random.Random(20261212)
    compared = rejected = 0
    for i in range(400):
        body = build(rnd, 4)
        mutation = MUTATIONS[i % len(MUTATIONS)]
        body = mutation(body, rnd)
        xml = f'<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M">{body}</BehaviorTree></root>'
        theirs = btcpp_verdict(xml)
        _doc, diags = check_text(xml, PALETTE)
        ours = [d for d in diags if d.severity == Severity.ERROR]
        assert (theirs is not None) == bool(ours), f"BT.CPP: {theirs!r}; Treewright: {[(d.code, d.message) for d in ours]}\n{xml}"
        compared += 1
        rejected += theirs is not None
    assert compared == 400 and 60 < rejected < 340  # both outcomes well represented


@pytest.mark.parametrize(
    "xml",
    [
        '<root BTCPP_format="4"><BehaviorTree ID="A"><Ok/></BehaviorTree><BehaviorTree ID="B"><Ok/></BehaviorTree></root>',
        '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><SubTree ID="C"/></BehaviorTree></root>',
        '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><Ok/><Ok/></BehaviorTree></root>',
        '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><Action name="x"/></BehaviorTree></root>',
        '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><Switch2 variable="1" case_1="1" case_2="2"><Ok/></Switch2></BehaviorTree></root>',
        '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><TryCatch><Ok/></TryCatch></BehaviorTree></root>',
        '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><SubTree ID="B"><Ok/></SubTree></BehaviorTree><BehaviorTree ID="B"><Ok/></BehaviorTree></root>',
        '<root BTCPP_format="4" main_tree_to_execute="A"><TreeNodesModel/><TreeNodesModel/><BehaviorTree ID="A"><Ok/></BehaviorTree></root>',
    ],
)
def test_structural_rejections_match(xml):
    theirs = btcpp_verdict(xml)
    _doc, diags = check_text(xml, PALETTE)
    assert theirs is not None
    assert any(d.severity == Severity.ERROR for d in diags), theirs
