"""The built-in nodes the executor runs are the ones schemas/builtins-v4.json declares: the same IDs, each
with the same category (Control, Decorator, Action, Condition, SubTree) and the same port names.

The executor's side is treewright.sim.engine.executor.builtin_nodes(): the IDs of its dispatch tables
(CONTROLS, DECORATORS, BUILTIN_ACTIONS, BUILTIN_CONDITIONS, and SubTree), each with the ``provided_ports``
its class declares. Those declarations are held to the code in turn: the ports a class reads (the string
literals given to required / get_input / has_input / set_output / output_key / raw.get in its methods and
its bases') must be the ones it declares, and every declared port must be read."""
from __future__ import annotations

import ast
import inspect
import json
import re
import textwrap
from pathlib import Path

import pytest

from treewright.sim.engine import controls, decorators, leaves
from treewright.sim.engine.executor import BUILTIN_NAMES, Executor, builtin_nodes

SCHEMA = Path(__file__).resolve().parents[2] / "schemas" / "builtins-v4.json"

#: IDs schemas/builtins-v4.json lists that the executor deliberately does not run: ID -> why.
#: None today: every BT.CPP 4.10 built-in of the schema has an implementation.
NOT_RUN: dict[str, str] = {}

#: IDs the executor runs that the schema does not list: ID -> why. None today.
NOT_IN_SCHEMA: dict[str, str] = {}

#: declared ports that the node's class does not read because other code does: ID -> {port: the function
#: whose source must name it}
READ_ELSEWHERE: dict[str, dict[str, object]] = {
    # a SubTree's ports are its remappings: Executor._build_subtree reads _autoremap while it builds the
    # SubTree's blackboard; SubTreeNode only ticks the called tree's root
    "SubTree": {"_autoremap": Executor._build_subtree},
}

#: the Node / LeafContext methods that read a port by name, its first argument
_ACCESSORS = {"required", "get_input", "has_input", "set_output", "output_key"}
_ENGINE_MODULES = {m.__name__: m for m in (controls, decorators, leaves)}


def schema_nodes() -> dict[str, tuple[str, frozenset[str]]]:
    data = json.loads(SCHEMA.read_text())
    return {nid: (m["category"], frozenset(p["name"] for p in m["ports"])) for nid, m in data["nodes"].items()}


def implemented_nodes() -> dict[str, tuple[str, frozenset[str]]]:
    return {nid: (cat, frozenset(ports)) for nid, (cat, ports) in builtin_nodes().items()}


def differences(implemented: dict, declared: dict) -> list[str]:
    """What differs between the executor's built-ins and the schema's, the exception lists applied."""
    out = []
    for nid in sorted(set(declared) - set(implemented) - set(NOT_RUN)):
        out.append(f"{nid}: in {SCHEMA.name}, but the executor does not run it")
    for nid in sorted(set(implemented) - set(declared) - set(NOT_IN_SCHEMA)):
        out.append(f"{nid}: the executor runs it, but {SCHEMA.name} does not declare it")
    for nid in sorted(set(implemented) & set(declared)):
        (cat_i, ports_i), (cat_d, ports_d) = implemented[nid], declared[nid]
        if cat_i != cat_d:
            out.append(f"{nid}: the executor runs it as a {cat_i}, {SCHEMA.name} says {cat_d}")
        if ports_i != ports_d:
            out.append(f"{nid}: ports {sorted(ports_i)} in the executor, {sorted(ports_d)} in {SCHEMA.name}")
    return out


def test_the_executor_runs_the_built_ins_the_schema_declares():
    assert differences(implemented_nodes(), schema_nodes()) == []


def test_the_exception_lists_are_not_stale():
    declared, implemented = schema_nodes(), implemented_nodes()
    for nid in NOT_RUN:
        assert nid in declared and nid not in implemented, f"NOT_RUN[{nid!r}] no longer applies"
    for nid in NOT_IN_SCHEMA:
        assert nid in implemented and nid not in declared, f"NOT_IN_SCHEMA[{nid!r}] no longer applies"


def test_builtin_names_are_the_builtin_nodes():
    assert BUILTIN_NAMES == frozenset(builtin_nodes())


@pytest.mark.parametrize(("implemented", "declared", "expected"), [
    ({"A": ("Action", frozenset())}, {"A": ("Action", frozenset()), "B": ("Action", frozenset())},
     ["B: in builtins-v4.json, but the executor does not run it"]),
    ({"A": ("Action", frozenset()), "C": ("Control", frozenset())}, {"A": ("Action", frozenset())},
     ["C: the executor runs it, but builtins-v4.json does not declare it"]),
    ({"A": ("Action", frozenset())}, {"A": ("Condition", frozenset())},
     ["A: the executor runs it as a Action, builtins-v4.json says Condition"]),
    ({"A": ("Action", frozenset({"x"}))}, {"A": ("Action", frozenset({"x", "y"}))},
     ["A: ports ['x'] in the executor, ['x', 'y'] in builtins-v4.json"]),
])
def test_a_difference_is_reported(implemented, declared, expected):
    assert differences(implemented, declared) == expected


# -- provided_ports against the code ------------------------------------------------------------------

def _port_arg(call: ast.Call) -> str | re.Pattern | None:
    """The port name a call reads: a literal, or a pattern for an f-string (``case_{i + 1}``)."""
    f = call.func
    if not isinstance(f, ast.Attribute) or not call.args:
        return None
    reads = f.attr in _ACCESSORS or (f.attr == "get" and isinstance(f.value, ast.Attribute) and f.value.attr == "raw")
    if not reads:
        return None
    arg = call.args[0]
    if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
        return arg.value
    if isinstance(arg, ast.JoinedStr):
        parts = [re.escape(v.value) if isinstance(v, ast.Constant) else ".+" for v in arg.values]
        return re.compile("".join(parts))
    return None  # a variable: a generic accessor (Node.get_input, LeafContext.get_input)


def ports_read(cls: type) -> list[str | re.Pattern]:
    """The port names the methods of ``cls`` and of its bases in the engine read."""
    found = []
    for klass in cls.__mro__:
        if klass.__module__ not in _ENGINE_MODULES and klass.__module__ != __name__:
            continue
        try:
            source = textwrap.dedent(inspect.getsource(klass))
        except (OSError, TypeError):  # a class made by type() (SwitchN): its code is its base's
            continue
        for node in ast.walk(ast.parse(source)):
            if isinstance(node, ast.Call):
                port = _port_arg(node)
                if port is not None:
                    found.append(port)
    return found


def _matches(read: str | re.Pattern, port: str) -> bool:
    return read == port if isinstance(read, str) else read.fullmatch(port) is not None


def _implementation(nid: str) -> type:
    for table in (controls.CONTROLS, decorators.DECORATORS, leaves.BUILTIN_LEAVES):
        if nid in table:
            return table[nid]
    assert nid == "SubTree"
    return decorators.SubTreeNode


@pytest.mark.parametrize("nid", sorted(builtin_nodes()))
def test_a_node_declares_the_ports_its_code_reads(nid):
    cls = _implementation(nid)
    declared = set(cls.provided_ports)
    reads = ports_read(cls)
    undeclared = [r if isinstance(r, str) else r.pattern for r in reads if not any(_matches(r, p) for p in declared)]
    assert undeclared == [], f"{cls.__name__} reads ports its provided_ports does not name"
    elsewhere = READ_ELSEWHERE.get(nid, {})
    unread = sorted(p for p in declared if p not in elsewhere and not any(_matches(r, p) for r in reads))
    assert unread == [], f"{cls.__name__} declares ports its code never reads"
    for port, reader in elsewhere.items():
        assert port in declared, f"READ_ELSEWHERE[{nid!r}] names {port}, which {cls.__name__} does not declare"
        assert f'"{port}"' in inspect.getsource(reader), f"{reader.__qualname__} no longer reads {port}"
        assert not any(_matches(r, port) for r in reads), f"{cls.__name__} reads {port} itself now"


class _Probe(leaves.Leaf):  # what ports_read must find (and must not) in a class of its own
    provided_ports = ("a",)

    def on_start(self):
        node = self.ctx._node
        node.required("a", "Probe")
        node.raw.get("b")
        self.ctx.get_input(f"c_{1 + 1}")
        self.ctx.get_input(self.info.name)  # not a literal: not a port of this class
        return {"d": 1}.get("d")  # not raw.get: not a port


def test_ports_read_finds_literals_and_f_strings():
    reads = ports_read(_Probe)
    assert [r for r in reads if isinstance(r, str)] == ["a", "b"]
    patterns = [r for r in reads if not isinstance(r, str)]
    assert len(patterns) == 1 and _matches(patterns[0], "c_2") and not _matches(patterns[0], "d")
