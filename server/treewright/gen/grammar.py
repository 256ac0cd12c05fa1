"""An EBNF grammar (xgrammar dialect, also valid GBNF) of the v4 trees a palette allows.

The grammar accepts exactly one document:

    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree"> NODE </BehaviorTree>
    </root>

where NODE is a built-in control or decorator (with its ports) or a leaf: a
built-in leaf or one of the palette's actions and conditions, each with only its
declared ports (required ones always present, values shaped by the port's type,
output ports as blackboard keys). Child counts follow the node models (a
decorator exactly one child, IfThenElse 2-3, ...). Depth and children per node
are bounded so that every derivation is finite and short: even a random model
must close the tree within the token budget.

Built-ins whose values are scripts (Script, ScriptCondition, Precondition) or
that only make sense with blackboard plumbing (Switch*, Loop*, SetBlackboard,
UnsetBlackboard, *Updated*, SubTree) are left out by default: the generator
cannot check a script's meaning, and the tasks do not need them.

Grounded decoding: given a ``Grounding`` (gen/grounding.py: the numbers and strings a
task description and the palette give), a palette input port's literal value is one
of those values (or a blackboard key) instead of any text of its type, and the
built-in counts (num_attempts, num_cycles) and millisecond ports (Timeout, Delay,
Sleep) take grounded numbers; see gen/grounding.py for where the restriction does
not apply. Without a grounding (or with ``grounded=False``) the grammar is the free one.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass

from ..bt.palette import NodeModel, Palette, PortModel
from ..check import types as T
from . import grounding as G
from .grounding import Grounding

EXCLUDED_BUILTINS = frozenset([
    "Script", "ScriptCondition", "Precondition", "SetBlackboard", "UnsetBlackboard", "SubTree",
    "Switch2", "Switch3", "Switch4", "Switch5", "Switch6", "LoopInt", "LoopBool", "LoopDouble", "LoopString",
    "SkipUnlessUpdated", "WaitValueUpdate", "WasEntryUpdated", "EntryUpdated",
])
TREE_ID = "MainTree"


#: children per control node the grammar allows by default: a long job's main Sequence has that many
#: (the paper's assembly task has 19 steps; 12, the old bound, cut such trees short)
MAX_CHILDREN = 32
MAX_DEPTH = 6


@dataclass
class GrammarOptions:
    max_depth: int = MAX_DEPTH  # levels of nodes under <BehaviorTree>
    max_children: int = MAX_CHILDREN  # per control node
    max_value_chars: int = 48
    max_ws: int = 40  # whitespace characters between tags
    include_builtin_leaves: bool = True
    exclude: frozenset = EXCLUDED_BUILTINS
    grounded: bool = True  # restrict literal values to a grounding, when build_grammar is given one


def _lit(s: str) -> str:
    return json.dumps(s)  # a double-quoted EBNF literal with JSON escapes


def _rule_name(prefix: str, name: str) -> str:
    return prefix + "_" + re.sub(r"[^A-Za-z0-9]", "_", name)


def _xml_attr(v: str) -> str:
    return v.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")


def _free_rule(port: PortModel) -> str:
    k = T.kind(port.type)
    return {"int": "vint", "uint": "vuint", "double": "vnum", "bool": "vbool", "status": "vstatus"}.get(k, "vstr")


class _GroundedRules:
    """The rules of grounded values (``gstr``, ``gint``, ...), made when a port first needs one."""

    def __init__(self, grounding: Grounding, opts: GrammarOptions):
        self.g = grounding
        self.opts = opts
        self.rules: dict[str, str | None] = {}  # name -> rule text, None: nothing fits (free rule)

    def _rule(self, name: str, values: list[str]) -> str | None:
        if name not in self.rules:
            vals = list(dict.fromkeys(values))
            self.rules[name] = (f"{name} ::= " + " | ".join([_lit(_xml_attr(v)) for v in vals] + ["bbkey"])
                                if vals else None)
        return name if self.rules[name] is not None else None

    def for_port(self, model: NodeModel, port: PortModel) -> str | None:
        """A grounded rule name for the port, or None to keep the free rule."""
        k = T.kind(port.type)
        if model.builtin:
            if (model.name, port.name) in G.BUILTIN_COUNT_PORTS:
                ints = G.numbers_for("int", self.g.numbers)
                return self._rule("gcount", ints + ["-1"]) if ints else None
            if (model.name, port.name) in G.BUILTIN_MSEC_PORTS:
                return self._rule("gmsec", G.as_milliseconds(self.g.numbers))
            return None
        if k in ("int", "uint", "double"):
            return self._rule({"int": "gint", "uint": "guint", "double": "gnum"}[k], G.numbers_for(k, self.g.numbers))
        if G.is_stringish(port) and not G.is_free_text(port):
            return self._rule("gstr", [v for v in self.g.strings if len(v) <= self.opts.max_value_chars])
        return None


def _value_rule(model: NodeModel, port: PortModel, opts: GrammarOptions, grounded: _GroundedRules | None) -> str:
    """The rule for one port's value (between the quotes)."""
    if port.direction in ("output", "inout"):
        return "bbkey"
    return (grounded and grounded.for_port(model, port)) or _free_rule(port)


#: the coordinates of one point: a node with both ports of a pair as optional input ports without a default
#: gets both or neither (a small model otherwise writes <FlyTo lon="45.46"/>: the latitude's value in the
#: longitude, no latitude); a third coordinate (z, altitude) stays optional on its own. Lower-case names.
COORDINATE_GROUPS = (("x", "y"), ("lat", "lon"), ("lat", "lng"), ("latitude", "longitude"))


def _coordinate_group(model: NodeModel) -> list[str]:
    """The palette ports of ``model`` that make one point (COORDINATE_GROUPS), in the palette's order; [] if none."""
    if model.builtin:
        return []
    free = {p.name.lower(): p.name for p in model.ports.values()
            if p.direction == "input" and not p.required and p.default is None}
    for group in COORDINATE_GROUPS:
        if all(g in free for g in group):
            names = {free[g] for g in group}
            return [n for n in model.ports if n in names]
    return []


def _attrs(model: NodeModel, opts: GrammarOptions, grounded: _GroundedRules | None = None) -> str:
    parts = ['( " name=\\"" vname "\\"" )?']
    group = _coordinate_group(model)
    def attr(p: PortModel) -> str:
        return f'" {p.name}=\\"" {_value_rule(model, p, opts, grounded)} "\\""'

    for p in model.ports.values():
        if p.name in group:
            if p.name == group[0]:  # the whole point at its first port's place
                parts.append("( " + " ".join(attr(model.ports[q]) for q in group) + " )?")
            continue
        parts.append(attr(p) if p.required else f"( {attr(p)} )?")
    return " ".join(parts)


def build_grammar(palette: Palette, opts: GrammarOptions | None = None, grounding: Grounding | None = None) -> str:
    """EBNF text for the palette (its built-ins plus user models); with a grounding (and
    ``opts.grounded``), port values restricted to the grounded literals (see the module doc)."""
    opts = opts or GrammarOptions()
    grounded = _GroundedRules(grounding, opts) if grounding is not None and opts.grounded else None
    nodes = palette.nodes
    controls = [m for n, m in nodes.items() if m.category == "Control" and n not in opts.exclude]
    decorators = [m for n, m in nodes.items() if m.category == "Decorator" and n not in opts.exclude]
    leaves = [m for n, m in nodes.items() if m.category in ("Action", "Condition") and n not in opts.exclude
              and (opts.include_builtin_leaves or not m.builtin)]
    if not leaves:
        raise ValueError("the palette has no action or condition to build a tree from")
    R: list[str] = []
    head = f'<root BTCPP_format="4" main_tree_to_execute="{TREE_ID}">'
    R.append(f'root ::= {_lit(head)} ws {_lit(f"<BehaviorTree ID={chr(34)}{TREE_ID}{chr(34)}>")} ws node1 ws '
             f'"</BehaviorTree>" ws "</root>"')
    # between elements: nothing, or one line break and an indent (no runs of spaces, no blank lines: a hot
    # sample would otherwise spend its tokens on layout); inside a tag, before ">" or "/>": one space at most
    R.append(f'ws ::= ("\\n" [ \\t]{{0,{opts.max_ws}}})?')
    R.append('tws ::= " "?')
    R.append(f'vname ::= [A-Za-z0-9_ .:-]{{0,{min(32, opts.max_value_chars)}}}')
    # no markup characters, no control characters (XML 1.0 forbids most; a newline in a value is noise)
    R.append(f'vstr ::= [^"<>&\\x00-\\x1f\\ufffe\\uffff]{{0,{opts.max_value_chars}}}')
    R.append(f'bbkey ::= "{{" [A-Za-z_@] [A-Za-z0-9_]{{0,{min(30, opts.max_value_chars)}}} "}}"')
    R.append('vint ::= "-"? [0-9]{1,9} | bbkey')
    R.append('vuint ::= [0-9]{1,9} | bbkey')
    R.append('vnum ::= "-"? [0-9]{1,9} ("." [0-9]{1,6})? | bbkey')
    R.append('vbool ::= "true" | "false" | bbkey')
    R.append('vstatus ::= "SUCCESS" | "FAILURE" | "RUNNING" | "SKIPPED" | bbkey')
    # a leaf rule and an element-head rule per model
    leaf_rules = []
    for m in leaves:
        r = _rule_name("leaf", m.name)
        R.append(f'{r} ::= "<" {_lit(m.name)} {_attrs(m, opts, grounded)} tws "/>"')
        leaf_rules.append(r)
    R.append("leaf ::= " + " | ".join(leaf_rules))
    heads = {}
    for m in controls + decorators:
        h = _rule_name("open", m.name)
        R.append(f'{h} ::= "<" {_lit(m.name)} {_attrs(m, opts, grounded)} tws ">"')
        heads[m.name] = h
    for d in range(1, opts.max_depth + 1):
        alts = ["leaf"]
        if d < opts.max_depth:
            nxt = f"node{d + 1}"
            for m in controls:
                lo, hi = m.children
                lo = max(1, lo)
                hi = opts.max_children if hi is None else min(hi, opts.max_children)
                if hi < lo:
                    continue
                kids = " ".join([f"ws {nxt}"] * lo) + (f" (ws {nxt}){{0,{hi - lo}}}" if hi > lo else "")
                r = _rule_name(f"ctl{d}", m.name)
                R.append(f'{r} ::= {heads[m.name]} {kids} ws "</" {_lit(m.name)} ">"')
                alts.append(r)
            for m in decorators:
                r = _rule_name(f"dec{d}", m.name)
                R.append(f'{r} ::= {heads[m.name]} ws {nxt} ws "</" {_lit(m.name)} ">"')
                alts.append(r)
        R.append(f"node{d} ::= " + " | ".join(alts))
    if grounded is not None:
        R.extend(r for r in grounded.rules.values() if r is not None)
    return "\n".join(R) + "\n"


class GrammarCache:
    """Compiled grammars per (tokenizer, grammar text): compile once, then a fresh
    LogitsProcessor for every generate call (it keeps matcher state)."""

    def __init__(self):
        self._info = {}
        self._compiled = {}

    def compiled(self, tokenizer, vocab_size: int, stop_ids: list[int], ebnf: str):
        import xgrammar as xgr

        tk = (id(tokenizer), vocab_size, tuple(stop_ids))
        if tk not in self._info:
            info = xgr.TokenizerInfo.from_huggingface(tokenizer, vocab_size=vocab_size, stop_token_ids=stop_ids)
            self._info[tk] = (info, xgr.GrammarCompiler(info))
        key = (tk, ebnf)
        if key not in self._compiled:
            self._compiled[key] = self._info[tk][1].compile_grammar(ebnf)
        return self._compiled[key]

    def logits_processor(self, tokenizer, vocab_size: int, stop_ids: list[int], ebnf: str):
        import xgrammar.contrib.hf as xhf

        return xhf.LogitsProcessor(self.compiled(tokenizer, vocab_size, stop_ids, ebnf))


GRAMMARS = GrammarCache()
