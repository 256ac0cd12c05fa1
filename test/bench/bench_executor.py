"""Executor speed: root ticks per second on a 1,000-node port-less tree, and the
ratio to behaviortreepy (real BehaviorTree.CPP 4, C++) on the same XML in the same process.

    .venv/bin/python test/bench/bench_executor.py [--seconds 2]

Two variants of the tree: leaves are BT.CPP built-ins (AlwaysSuccess/AlwaysFailure:
no Python in BT.CPP's tick at all), or user leaves (a Python callback per leaf in
both engines, which is what a simulation runs). Every tick visits 889 of the
1,000 nodes and completes (the root is reset and starts again).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "server"))

import behaviortreepy as bt  # noqa: E402

from treewright.bt.document import Document  # noqa: E402
from treewright.sim.executor import Executor, Status, function_leaf  # noqa: E402

BLOCKS = 111


def block(ok: str, ko: str) -> str:
    # 9 nodes: Fallback, Inverter, leaf, Sequence, leaf, leaf, ForceSuccess, leaf, leaf (never ticked)
    return (f"<Fallback><Inverter><{ok}/></Inverter><Sequence><{ok}/><{ok}/>"
            f"<ForceSuccess><{ko}/></ForceSuccess></Sequence><{ok}/></Fallback>")


def xml(ok: str, ko: str) -> str:
    body = "".join(block(ok, ko) for _ in range(BLOCKS))
    return f'<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence>{body}</Sequence></BehaviorTree></root>'


def rate(fn, seconds: float) -> float:
    n = 0
    t0 = time.perf_counter()
    while True:
        for _ in range(10):
            fn()
        n += 10
        dt = time.perf_counter() - t0
        if dt >= seconds:
            return n / dt


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=2.0)
    args = ap.parse_args()

    results = []
    for label, ok, ko in (("built-in leaves", "AlwaysSuccess", "AlwaysFailure"), ("Python leaves", "Ok", "Ko")):
        text = xml(ok, ko)
        doc = Document(text)
        leaves = {"Ok": function_leaf(lambda ctx: Status.SUCCESS), "Ko": function_leaf(lambda ctx: Status.FAILURE)}
        ours = Executor(doc, leaves, record=False)
        assert len(ours.nodes) == 1 + BLOCKS * 9, len(ours.nodes)
        ours_rec = Executor(doc, leaves, record=True)

        f = bt.BehaviorTreeFactory()
        f.register_simple_action("Ok", lambda node: bt.NodeStatus.SUCCESS)
        f.register_simple_action("Ko", lambda node: bt.NodeStatus.FAILURE)
        tree = f.create_tree_from_text(text)
        assert tree.tick_exactly_once() == bt.NodeStatus.SUCCESS
        assert ours.tick_once() is Status.SUCCESS

        def tick_rec():
            ours_rec.tick_once()
            if len(ours_rec._log) > 300_000:  # keep memory flat; build the trace as a report would
                ours_rec.trace
                ours_rec.clear_records()

        r_bt = rate(tree.tick_exactly_once, args.seconds)
        r_ours = rate(ours.tick_once, args.seconds)
        r_rec = rate(tick_rec, args.seconds)
        results.append((label, r_bt, r_ours, r_rec))

    print(f"tree: {1 + BLOCKS * 9} nodes, 889 ticked per root tick")
    print(f"{'leaves':<16} {'BT.CPP ticks/s':>15} {'ours ticks/s':>13} {'ours+trace':>11} {'ratio ours/BT.CPP':>18}")
    for label, r_bt, r_ours, r_rec in results:
        print(f"{label:<16} {r_bt:15.0f} {r_ours:13.0f} {r_rec:11.0f} {r_ours / r_bt:18.4f}")
    for label, r_bt, r_ours, r_rec in results:
        print(f"{label}: node visits/s ours {r_ours * 889:,.0f} (with trace {r_rec * 889:,.0f}), "
              f"BT.CPP {r_bt * 889:,.0f}; ours is {r_bt / r_ours:.1f}x slower")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
