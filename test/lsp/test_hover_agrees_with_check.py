"""The editor and the checker read a port the same way (issue 11): for every port of the nine task palettes
and of the shipped Nav2 palette, hover (ide.hover) and completion (ide.complete) say what the checker
(check_text) judges with, on required-ness, type and default. Each palette is given twice: as a palette file,
and written into the document as its own <TreeNodesModel> (which the editor reads from its tolerant scan).

The checker's required-ness is what it does (BT101 on a node without the port); its type and default are
those of the model it judged with. Hover shows "(required)" only for a port without a default, so
completion's order (required ports first) is compared as well."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from treewright import ide
from treewright.bt.palette import Palette, load_palette_file, resolve
from treewright.check import check_text

ROOT = Path(__file__).resolve().parents[2]
PALETTES = sorted((ROOT / "tasks").glob("*/palette.xml")) + [ROOT / "test" / "data" / "nav2" / "nav2_tree_nodes.xml"]

_PORT_LINE = re.compile(r"- `(?P<name>[^`]+)`(?:: (?P<type>.+?))? \((?P<dir>input|output|inout)\)(?P<rest>.*)", re.S)
_BT101 = re.compile(r"needs a value for port ([^\s,]+)")


def test_the_palettes_are_there():
    assert len(PALETTES) == 10 and all(p.is_file() for p in PALETTES)


def _tree_nodes_models(path: Path) -> str:
    """The palette file's <TreeNodesModel> elements as written, to paste into a document."""
    found = re.findall(r"<TreeNodesModel>.*?</TreeNodesModel>", path.read_text(encoding="utf-8"), re.S)
    assert found, path
    return "\n".join(found)


def _document(models: list, own: str = "") -> tuple[str, dict, dict]:
    """A tree with two instances of each model: <M /> without ports and <M p="..."/> with all of them.
    Returns the text, model -> offset of the cursor in the bare tag (after '<M '), and
    (model, port) -> offset of the port's attribute name in the full tag."""
    lines, bare, full = [], {}, {}
    head = '<root BTCPP_format="4">\n  <BehaviorTree ID="Main">\n    <Sequence>\n'
    pos = len(head)
    for m in models:
        for kind in ("bare", "full"):
            line = f"      <{m.name} "
            if kind == "bare":
                bare[m.name] = pos + len(line)
                line += "/>"
            else:
                for p in m.ports:
                    full[(m.name, p)] = pos + len(line) + 1
                    line += f'{p}="{{{p}}}" '
                line += "/>"
            lines.append(line)
            pos += len(line) + 1
    text = head + "\n".join(lines) + "\n    </Sequence>\n  </BehaviorTree>\n" + own + "\n</root>\n"
    return text, bare, full


def _from_hover(markdown: str, model: str, port: str) -> tuple[str | None, str | None, bool]:
    head = f"Port of **{model}**\n\n"
    assert markdown.startswith(head), markdown
    m = _PORT_LINE.fullmatch(markdown[len(head):])
    assert m and m.group("name") == port, markdown
    rest = m.group("rest")
    default = rest[4:rest.index("`", 4)] if rest.startswith(" = `") else None
    return m.group("type"), default, rest.startswith(" (required)")


def _from_completion(items) -> dict[str, tuple[str | None, str | None, bool]]:
    out = {}
    for c in items:
        if c.kind != "port":
            continue
        ty, _, df = c.detail.split(" · ", 1)[1].partition(" = ")
        ty = ty.removesuffix(" (required)")
        out[c.label] = (None if ty == "any type" else ty, df or None, c.sort.startswith("0"))
    return out


def _agree(text: str, palette: Palette, models: list, bare: dict, full: dict) -> int:
    """Assert hover and completion agree with the checker on every port; the number of ports compared."""
    doc, diags = check_text(text, palette)
    required = {}
    for d in diags:
        if d.code == "BT101":
            m = next(name for name, off in bare.items() if off - len(name) - 1 == d.span.start)
            required.setdefault(m, set()).add(_BT101.search(d.message).group(1))
    snap = ide.Snapshot(text, palette)
    n = 0
    for m in models:
        checked = doc.palette.get(m.name)
        offered = _from_completion(ide.complete(snap, bare[m.name]))
        for p in m.ports:
            port = checked.ports[p]
            want = (port.type, port.default, p in required.get(m.name, set()))
            assert port.required == want[2], (m.name, p)  # the checker does what its model says
            h = ide.hover(snap, full[(m.name, p)])
            assert h is not None, (m.name, p)
            assert _from_hover(h[0], m.name, p) == want, (m.name, p, h[0])
            assert offered[p] == want, (m.name, p, offered[p])
            n += 1
    return n


@pytest.mark.parametrize("path", PALETTES, ids=lambda p: p.parent.name if p.name == "palette.xml" else p.stem)
def test_hover_agrees_with_check_palette_file(path: Path):
    models = load_palette_file(path)
    palette, warnings = resolve([str(path)])
    assert warnings == []
    text, bare, full = _document(models)
    assert _agree(text, palette, models, bare, full) == sum(len(m.ports) for m in models)


@pytest.mark.parametrize("path", PALETTES, ids=lambda p: p.parent.name if p.name == "palette.xml" else p.stem)
def test_hover_agrees_with_check_own_tree_nodes_model(path: Path):
    models = load_palette_file(path)
    text, bare, full = _document(models, _tree_nodes_models(path))
    snap = ide.Snapshot(text)
    assert [m.name for m in snap.document_models] == [m.name for m in models]
    assert _agree(text, Palette("4"), models, bare, full) == sum(len(m.ports) for m in models)


def test_the_nav2_palette_has_what_the_readers_disagreed_on():
    """Types written with references (vector&lt;string&gt;): the document reader must decode them."""
    models = load_palette_file(PALETTES[-1])
    assert sum(len(m.ports) for m in models) > 300
    assert any("<" in (p.type or "") for m in models for p in m.ports.values())


OWN = """  <TreeNodesModel>
    <Action ID="Own">
      <input_port name="true_default" type="int" required="true" default="1">required, but has a default</input_port>
      <input_port name="one" type="int" required="1"/>
      <input_port name="false" type="int" required="false"/>
      <input_port name="upper" required="TRUE"/>
      <input_port name="typed" type="std::vector&lt;int&gt;" default="1;2"/>
      <output_port name="out" type="double" required="true"/>
    </Action>
  </TreeNodesModel>"""


def _own_document():
    models = ide.Snapshot(f'<root BTCPP_format="4">{OWN}</root>').document_models
    assert [m.name for m in models] == ["Own"]
    return models, *_document(models, OWN)


def test_own_tree_nodes_model_required_and_default_spellings():
    models, text, bare, full = _own_document()
    assert _agree(text, Palette("4"), models, bare, full) == 6
    doc, _ = check_text(text)
    ports = doc.palette.get("Own").ports
    assert {p for p, m in ports.items() if m.required} == {"one", "upper", "out"}
    assert (ports["true_default"].default, ports["typed"].type) == ("1", "std::vector<int>")


def test_own_tree_nodes_model_while_typing():
    """A document being typed (its TreeNodesModel not closed, a port tag cut short) is still read, by the
    same reader: what is there agrees with the checker's reading of the finished document."""
    models, text, bare, full = _own_document()
    cut = text.index('<output_port name="out"') + len('<output_port name="o')
    typing = text[:cut]
    snap = ide.Snapshot(typing)
    assert snap.parsed.root is None  # not well-formed
    doc, _ = check_text(text)
    for p in ("true_default", "one", "false", "upper", "typed"):
        port = doc.palette.get("Own").ports[p]
        h = ide.hover(snap, full[("Own", p)])
        assert h is not None and _from_hover(h[0], "Own", p) == (port.type, port.default, port.required), h
