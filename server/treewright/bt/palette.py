"""Node palettes: what nodes exist, their category, ports and child rules.

One source for the validator, completion, hover, the generator's grammar and
the executor. Built-ins come from ``schemas/builtins-v4.json`` (or -v3);
users add TreeNodesModel files (the format Groot2 reads and writes), and a
document may carry its own <TreeNodesModel>.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from .. import SCHEMAS
from . import version as V
from .files import FILES, read_regular
from .parse import parse_xml
from .source import decode

CATEGORIES = ("Action", "Condition", "Control", "Decorator", "SubTree")
PORT_TAGS = {"input_port": "input", "output_port": "output", "inout_port": "inout", "bidirectional_port": "inout"}
#: elements a model may hold besides its ports (Groot2 writes description and MetadataFields)
MODEL_INFO_TAGS = frozenset(["description", "MetadataFields", "metadata"])
#: attributes every node accepts (BT.CPP reserved attributes)
RESERVED_ATTRS = frozenset(
    ["name", "ID", "_autoremap", "_failureIf", "_successIf", "_skipIf", "_while",
     "_onHalted", "_onFailure", "_onSuccess", "_post", "_description", "_uid", "_fullpath"]
)
SCRIPT_ATTRS = frozenset(["_failureIf", "_successIf", "_skipIf", "_while", "_onHalted", "_onFailure", "_onSuccess", "_post"])
#: the built-in sequences: each child runs after the one before succeeds, so a child that did no part of the
#: job can go without changing what the others do
SEQUENCE_CONTROLS = frozenset(["Sequence", "AsyncSequence", "SequenceWithMemory", "ReactiveSequence"])
#: the built-in controls that tick their children one after another in document order, so that moving a
#: child earlier makes it act earlier (not Parallel*, whose children run together, nor IfThenElse,
#: WhileDoElse, TryCatch and Switch*, whose children have fixed roles by position)
IN_ORDER_CONTROLS = SEQUENCE_CONTROLS | frozenset(["Fallback", "AsyncFallback", "ReactiveFallback"])
DEFAULT_CHILDREN = {"Action": (0, 0), "Condition": (0, 0), "Control": (1, None), "Decorator": (1, 1), "SubTree": (0, 0)}


class PaletteError(Exception):
    """A palette file that cannot be read; the message says why and where."""


@dataclass(frozen=True)
class PortModel:
    name: str
    direction: str  # input | output | inout
    type: str | None = None
    default: str | None = None
    description: str = ""
    #: must be set in the XML. Built-ins: no default. Palette files: required="true"
    #: on the port element (a Treewright extension Groot2 ignores), since BT.CPP
    #: leaves optional ports without defaults to the node's code.
    required: bool = False
    #: BT.CPP declares the port without a type although the table names its element type (for the
    #: executor's conversion of a literal): its entries take any type (GENERIC_BUILTIN_PORTS)
    generic: bool = False

    @property
    def entry_type(self) -> str | None:
        """The type BT.CPP gives a blackboard entry this port creates (None: any)."""
        return None if self.generic else self.type

    @property
    def reads(self) -> bool:
        return self.direction in ("input", "inout")

    @property
    def writes(self) -> bool:
        return self.direction in ("output", "inout")


@dataclass
class NodeModel:
    name: str
    category: str
    ports: dict[str, PortModel] = field(default_factory=dict)
    children: tuple[int, int | None] = (0, 0)
    description: str = ""
    source: str = "builtin"  # builtin | document | a palette file path
    builtin: bool = False
    #: tags inside the model that are neither ports nor descriptions (a warning: they are ignored)
    unknown_tags: tuple[str, ...] = ()


#: BT.CPP 4.10 declares Loop*'s queue as an untyped BidirectionalPort, so it accepts a SharedQueue<T> or a
#: std::vector<T> entry (loop_node.h, Issue #969)
GENERIC_BUILTIN_PORTS = frozenset((f"Loop{t}", "queue") for t in ("Int", "Bool", "Double", "String"))


def _load_builtins(fmt: str) -> dict[str, NodeModel]:
    data = json.loads((SCHEMAS / f"builtins-v{fmt}.json").read_text())
    out = {}
    for name, d in data["nodes"].items():
        ports = {
            p["name"]: PortModel(
                p["name"], p["direction"], p.get("type"), p.get("default"), p.get("description", ""),
                p.get("default") is None and p["direction"] != "output" and not p["name"].startswith("_"),
                fmt != "3" and (name, p["name"]) in GENERIC_BUILTIN_PORTS,
            )
            for p in d["ports"]
        }
        lo, hi = d["children"]
        out[name] = NodeModel(name, d["category"], ports, (lo, hi), d.get("description", ""), "builtin", True)
    return out


@lru_cache(maxsize=2)
def builtins(fmt: str = "4") -> dict[str, NodeModel]:
    return _load_builtins("3" if fmt == "3" else "4")


def models_from_tree_nodes_model(tnm, source: str) -> list[NodeModel]:
    """NodeModels from an lxml <TreeNodesModel> element."""
    out = []
    for el in tnm:
        if not isinstance(el.tag, str) or el.tag not in CATEGORIES:
            continue
        nid = el.get("ID") or el.get("name")
        if not nid:
            continue
        ports = {}
        unknown = tuple(dict.fromkeys(p.tag for p in el if isinstance(p.tag, str) and p.tag not in PORT_TAGS
                                      and p.tag not in MODEL_INFO_TAGS))
        for p in el:
            if isinstance(p.tag, str) and p.tag in PORT_TAGS and p.get("name"):
                ports[p.get("name")] = PortModel(
                    p.get("name"), PORT_TAGS[p.tag], p.get("type"), p.get("default"), (p.text or "").strip(),
                    p.get("required", "").lower() in ("true", "1") and p.get("default") is None,
                )
        desc = ""
        for d in el:
            if isinstance(d.tag, str) and d.tag in ("description", "MetadataFields"):
                desc = (d.text or "").strip()
        out.append(NodeModel(nid, el.tag, ports, DEFAULT_CHILDREN[el.tag], desc, source, False, unknown))
    return out


def _load_file(path: str) -> tuple[NodeModel, ...]:
    """The models of one palette file (a regular file of at most 20 MB); PaletteError says what is wrong."""
    try:
        data = read_regular(path)
    except OSError as e:
        raise PaletteError(f"cannot read palette {path}: {e.strerror or e}") from e
    try:
        text = decode(data).text
    except Exception as e:  # an XML declaration naming a codec that is not text (base64, zlib, rot13)
        raise PaletteError(f"palette {path}: its encoding cannot be read ({type(e).__name__}: {e})") from e
    parsed = parse_xml(text)
    if parsed.root is None:
        line, col = parsed.index.position(parsed.problem.span.start)
        raise PaletteError(f"palette {path}:{line + 1}:{col + 1}: {parsed.problem.message}")
    root = parsed.root
    tnms = [root] if root.tag == "TreeNodesModel" else [e for e in root if e.tag == "TreeNodesModel"]
    if not tnms:
        raise PaletteError(f"palette {path}: no <TreeNodesModel> found (expected <root><TreeNodesModel>...)")
    models = []
    for t in tnms:
        models.extend(models_from_tree_nodes_model(t, path))
    return tuple(models)


def load_palette_file(path: str | Path) -> list[NodeModel]:
    """The models of a palette file, cached until the file changes (path, mtime, size: treewright.bt.files).
    Only regular files are read: a FIFO, device or directory is a PaletteError, never a wait."""
    p = Path(path)
    try:
        full = str(p.resolve())
        return list(FILES.get(full, _load_file, "palette"))
    except PaletteError:
        raise
    except OSError as e:
        raise PaletteError(f"cannot read palette {path}: {e.strerror or e}") from e
    except Exception as e:  # anything else a hostile file may cause is still the file's problem
        raise PaletteError(f"palette {path} could not be read: {type(e).__name__}: {e}") from e


class Palette:
    """Built-ins of one format plus user models (later ones win). A user model may refine a built-in of
    the same category (its own ports); one that names a built-in of another category is refused, as
    BehaviorTree.CPP refuses to register an ID twice, and kept in `conflicts` for a warning."""

    def __init__(self, fmt: str = "4", models: list[NodeModel] | None = None, version: tuple | None = None):
        self.format = fmt
        #: the BehaviorTree.CPP release whose rules and built-ins apply (treewright.bt.version)
        self.version = version or V.DEFAULT
        self.nodes: dict[str, NodeModel] = dict(builtins(fmt))
        if fmt != "3" and not V.has(self.version, "trycatch"):
            self.nodes.pop("TryCatch", None)
        self.user: dict[str, NodeModel] = {}
        self.conflicts: list[NodeModel] = []
        for m in models or []:
            self.add(m)

    def add(self, model: NodeModel) -> None:
        have = self.nodes.get(model.name)
        if have is not None and have.builtin and have.category != model.category:
            self.conflicts.append(model)
            return
        self.nodes[model.name] = model
        self.user[model.name] = model

    def conflict_message(self, model: NodeModel) -> str:
        b = self.nodes[model.name]
        return (f"{model.name} is a built-in {b.category} of BehaviorTree.CPP {self.format}, so this {model.category} model "
                "is ignored (BehaviorTree.CPP refuses to register a node ID twice): give your node another name.")

    def get(self, name: str) -> NodeModel | None:
        return self.nodes.get(name)

    def __contains__(self, name: str) -> bool:
        return name in self.nodes

    def names(self) -> list[str]:
        return list(self.nodes)

    def with_models(self, models: list[NodeModel], fmt: str | None = None) -> "Palette":
        p = Palette(fmt or self.format, list(self.user.values()), self.version)
        for m in models:
            p.add(m)
        return p

    @classmethod
    def from_files(cls, paths, fmt: str = "4", version: tuple | None = None) -> "Palette":
        """The palette of these files, without its warnings (see resolve). Raises PaletteError."""
        return resolve(paths, fmt, version)[0]

    def with_version(self, version: tuple | None) -> "Palette":
        """The same models under the rules of another BehaviorTree.CPP release."""
        return Palette(self.format, list(self.user.values()), version)

    def unknown_tag_warnings(self) -> list[str]:
        """One line per palette-file model holding tags the reader ignores."""
        return [f"palette {m.source}: model {m.name} holds <{'>, <'.join(m.unknown_tags)}>, which Treewright ignores "
                f"(ports are input_port, output_port, inout_port or bidirectional_port)"
                for m in self.user.values() if m.unknown_tags and m.source != "document"]


def resolve(paths, fmt: str = "4", version: tuple | None = None, *,
            strict: bool = True) -> tuple[Palette, list[str]]:
    """The one way a front end loads palettes: (the palette of the built-ins of ``fmt`` / ``version`` plus the
    models of these TreeNodesModel files, later ones winning; its warnings). Each warning is one line starting
    with ``palette``: a model that names a built-in of another category (ignored, as BT.CPP refuses it), a model
    holding tags the reader ignores. ``strict``: a file that cannot be read raises PaletteError (the CLI's
    usage error); otherwise it is left out and its problem comes first among the warnings (``palette not
    loaded: ...``; the editor's notes)."""
    models: list[NodeModel] = []
    warnings: list[str] = []
    for path in paths or []:
        try:
            models.extend(load_palette_file(path))
        except PaletteError as e:
            if strict:
                raise
            warnings.append(f"palette not loaded: {e}")
        except Exception as e:  # load_palette_file raises PaletteError only; this is a last guard
            if strict:
                raise
            warnings.append(f"palette not loaded: {path}: {type(e).__name__}: {e}")
    pal = Palette(fmt, models, version)
    warnings.extend(f"palette {c.source}: {pal.conflict_message(c)}" for c in pal.conflicts)
    warnings.extend(pal.unknown_tag_warnings())
    return pal, warnings
