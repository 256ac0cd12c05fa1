"""The BehaviorTree.CPP 4 executor's public names, where the code and tests that use them have always
imported them from. The executor is the package treewright.sim.engine (its docstring has the interface,
the semantics and the layout: blackboard, node, controls, decorators, leaves, executor)."""
from __future__ import annotations

from ..bt.status import Status
from ..bt.values import convert_from_string, convert_value
from ..check.size import MAX_TREE_NODES
from .engine.blackboard import Blackboard
from .engine.clock import Clock
from .engine.errors import ExecutorError, PortError, WallTimeExceeded
from .engine.executor import Executor, RunResult, TraceEvent
from .engine.leaves import FunctionLeaf, Leaf, LeafContext, ScriptedLeaf, function_leaf, scripted_leaf
from .engine.node import NodeInfo

__all__ = [
    "Status",
    "NodeInfo",
    "Leaf",
    "LeafContext",
    "Clock",
    "Executor",
    "ExecutorError",
    "PortError",
    "WallTimeExceeded",
    "MAX_TREE_NODES",
    "TraceEvent",
    "RunResult",
    "Blackboard",
    "ScriptedLeaf",
    "FunctionLeaf",
    "scripted_leaf",
    "function_leaf",
    "convert_from_string",
    "convert_value",
]
