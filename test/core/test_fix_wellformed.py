"""Quick fixes never break the XML: no fix is offered whose result does not parse, values are escaped
for the quote their attribute uses, and fix-all never trades a finding for a parse error.
Ends with a bounded fuzz (hypothesis) over mutated trees: every offered fix's result parses and the
fix changes nothing outside its own range."""
from __future__ import annotations

import random
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from lxml import etree

from treewright.bt.palette import NodeModel, Palette, PortModel
from treewright.bt.parse import parse_xml
from treewright.bt.scan import scan_tags
from treewright.bt.text import TextEdit, apply_edits
from treewright.check import check_text
from treewright.fix import apply_fix, fix_all
from treewright.bt import verify
from treewright.bt.edits import escape_attr

from core_helpers import NAV2_PALETTE, NAV2_TREES, v4

PAL = Palette("4", [
    NodeModel("MoveTo", "Action", {"x": PortModel("x", "input", "double"), "y": PortModel("y", "input", "double")}),
    NodeModel("Drive", "Action", {"x_pos": PortModel("x_pos", "input", "double")}),
])


def parses(text: str) -> bool:
    """XML (these documents have no spot that only tinyxml2 reads, and a fix must not add one)."""
    p = parse_xml(text)
    return p.root is not None and not p.tolerated


@pytest.fixture(params=["whole", "local"])
def mode(request, monkeypatch):
    """Each test twice: small documents reparsed whole, and the local check forced on."""
    if request.param == "local":
        monkeypatch.setattr(verify, "FULL_PARSE_BELOW", 0)
    return request.param


def all_fixes(text, palette=PAL):
    _doc, diags = check_text(text, palette)
    return [(d, f) for d in diags for f in d.fixes]


def test_rename_to_an_attribute_that_exists_is_not_offered(mode):
    text = v4('    <MoveTo x="1" y="2" yy="3"/>')
    fixes = all_fixes(text)
    titles = [f.title for d, f in fixes if d.code == "BT100"]
    assert "Rename to y" not in titles and "Remove yy" in titles
    for _d, f in fixes:
        assert parses(apply_fix(text, f)), f.title


def test_value_escaped_for_a_single_quoted_attribute(mode):
    text = ("<root BTCPP_format='4' main_tree_to_execute='Main'>\n"
            "  <BehaviorTree ID=\"W'rk\"><AlwaysSuccess/></BehaviorTree>\n"
            "  <BehaviorTree ID='Main'><SubTree ID='Wrk'/></BehaviorTree>\n</root>\n")
    (f,) = [f for d, f in all_fixes(text) if d.code == "BT300"]
    assert f.title == "Call W'rk"
    new = apply_fix(text, f)
    assert "<SubTree ID='W&apos;rk'/>" in new
    assert etree.fromstring(new.encode()).xpath("//SubTree/@ID") == ["W'rk"]
    r = fix_all(text)  # the fix is safe: fix-all applies it and the file still parses
    assert parses(r.text) and "SubTree ID='W&apos;rk'" in r.text


def test_escape_attr_for_each_quote():
    assert escape_attr("a\"b'c&<d") == "a&quot;b'c&amp;&lt;d"
    assert escape_attr("a\"b'c", "'") == "a\"b&apos;c"
    assert escape_attr("line\nnext\ttab") == "line&#10;next&#9;tab"
    assert escape_attr("plain") == "plain"


def test_fix_all_never_trades_a_finding_for_a_parse_error(mode):
    # two safe renames, each fine alone, give one attribute twice when applied in one round
    text = v4('    <Drive X_pos="1" x_Pos="2"/>')
    fixes = all_fixes(text)
    assert sum(f.title == "Rename to x_pos" and f.safe for _d, f in fixes) == 2
    r = fix_all(text, PAL)
    assert parses(r.text)
    assert r.text.count("x_pos=") == 1
    assert [d.code for d in r.diagnostics] == ["BT100"]


def test_guard_ranks_a_parse_error_worse_than_any_findings():
    from treewright.bt.text import Span
    from treewright.check import Diagnostic, Severity
    from treewright.fix.fixall import _Checked, _badness

    many = _Checked([Diagnostic("BT100", Severity.ERROR, "m", Span(0, 0))] * 1000, False)
    broken = _Checked([Diagnostic("BT001", Severity.ERROR, "m", Span(0, 0))], True)
    assert _badness(broken) > _badness(many)


@pytest.mark.parametrize("text,edits,ok", [
    (v4('    <MoveTo x="1" y="2"/>'), "rename x->y", False),
    (v4('    <MoveTo x="1" y="2"/>'), "value with quote", True),
    (v4('    <MoveTo x="1" y="2"/>'), "remove element", True),
    (v4('    <MoveTo x="1" y="2"/>'), "drop slash", False),
    (v4('    <!-- c --><MoveTo x="1"/>'), "cut comment", False),
    (v4('    <MoveTo x="1"/>&amp;'), "split reference", False),  # &mp;: only tinyxml2 reads it (BT007)
    (v4('    <Sequence><MoveTo x="1"/></Sequence>'), "rename tag one side", False),
    (v4('    <Sequence><MoveTo x="1"/></Sequence>'), "unwrap", True),
])
def test_local_check_agrees_with_a_whole_parse(text, edits, ok, monkeypatch):
    monkeypatch.setattr(verify, "FULL_PARSE_BELOW", 0)
    i = text.index("<MoveTo")
    if edits == "rename x->y":
        e = [TextEdit(i + 8, i + 9, "y")]
    elif edits == "value with quote":
        j = text.index('"1"') + 1
        e = [TextEdit(j, j + 1, escape_attr('1"'))]
    elif edits == "remove element":
        e = [TextEdit(i, text.index("/>", i) + 2, "")]
    elif edits == "drop slash":
        j = text.index("/>", i)
        e = [TextEdit(j, j + 1, "")]
    elif edits == "cut comment":
        j = text.index("-->")
        e = [TextEdit(j, j + 1, "")]
    elif edits == "split reference":
        j = text.index("&amp;")
        e = [TextEdit(j + 1, j + 2, "")]
    elif edits == "rename tag one side":
        j = text.index("<Sequence") + 1
        e = [TextEdit(j, j + 8, "Fallback")]
    else:
        s, t = text.index("<Sequence>"), text.index("</Sequence>")
        e = [TextEdit(s, s + len("<Sequence>"), ""), TextEdit(t, t + len("</Sequence>"), "")]
    v = verify.FixVerifier(parse_xml(text))
    assert v.ok(e) is ok
    assert parses(apply_edits(text, e)) is ok


# ---- the fuzz -----------------------------------------------------------------------------------

NAV2_PAL = Palette.from_files([NAV2_PALETTE])
SEEDS = [open(f).read() for f in NAV2_TREES[:4]] + [
    v4('    <Sequence>\n      <MoveTo x="1" y="2" yy="3"/>\n      <Drive X_pos="1" x_Pos="2"/>\n'
       '      <SubTree ID="Wrk"/>\n    </Sequence>') .replace("</root>", "  <BehaviorTree ID=\"W'rk\"><AlwaysSuccess/></BehaviorTree>\n</root>"),
]
FUZZ_PAL = Palette("4", list(NAV2_PAL.nodes.values()) + list(PAL.nodes.values()))
NAMES = ["MoveTo", "Drive", "Sequence", "SequenceStar", "Fallback", "Inverter", "RetryUntilSuccesful",
         "SubTree", "Parallel", "BlackboardCheckInt", "ComputePathToPose", "Unknown"]
ATTRS = ["x", "y", "yy", "X", "x_pos", "X_pos", "ID", "goal", "num_attempts", "success_threshold",
         "__shared_blackboard", "value_A", "name", "threshold"]
VALUES = ["3", "{x}", "{bad", "bad}", "{ x }", "W'rk", 'say "hi"', "a&b", "<", "Main", "", "true"]


def mutate(text: str, rnd: random.Random) -> str:
    root = etree.fromstring(text.encode())
    for _ in range(rnd.randint(1, 6)):
        nodes = [e for e in root.iter(etree.Element) if e is not root]
        el = rnd.choice(nodes)
        op = rnd.randrange(7)
        if op == 0:
            el.tag = rnd.choice(NAMES)
        elif op in (1, 2):
            el.set(rnd.choice(ATTRS), rnd.choice(VALUES))
        elif op == 3 and el.getparent() is not None and el.getparent() is not root:
            el.getparent().remove(el)
        elif op == 4:
            etree.SubElement(el, rnd.choice(NAMES), {rnd.choice(ATTRS): rnd.choice(VALUES)})
        elif op == 5 and el.attrib:
            del el.attrib[rnd.choice(list(el.attrib))]
        elif op == 6:
            el.insert(0, etree.Comment(" <note> "))
    out = etree.tostring(root, encoding="unicode")
    # some attributes single-quoted (those whose value holds no apostrophe)
    return re.sub(r'(\s[\w:.-]+)="([^"\']*)"', lambda m: f"{m.group(1)}='{m.group(2)}'" if rnd.random() < 0.4 else m.group(0), out)


@settings(max_examples=80, deadline=10000, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(SEEDS) - 1), st.randoms(use_true_random=False), st.booleans())
def test_fuzz_every_offered_fix_parses_and_stays_in_its_range(i, rnd, local):
    default = verify.FULL_PARSE_BELOW
    verify.FULL_PARSE_BELOW = 0 if local else default
    try:
        text = mutate(SEEDS[i], rnd)
        assert parses(text)
        _doc, diags = check_text(text, FUZZ_PAL)
        tags = scan_tags(text)
        root_children = [t for t in tags if t.parent == 0]
        for d in diags:
            for f in d.fixes:
                new = apply_fix(text, f)
                assert parses(new), (d.code, f.title, new)
                lo, hi = min(e.start for e in f.edits), max(e.end for e in f.edits)
                tail = len(text) - hi
                assert new[:lo] == text[:lo] and new[len(new) - tail:] == text[hi:]  # nothing outside its range
                if f.kind != "migrate":  # one element's business: inside one tree, or the root's start tag
                    assert (tags[0].start < lo and hi < tags[0].start_tag_end) or any(
                        t.start <= lo and hi <= t.end for t in root_children), (d.code, f.title)
        r = fix_all(text, FUZZ_PAL, profile=rnd.choice(["safe", "paper", "aggressive"]))
        assert parses(r.text)
    finally:
        verify.FULL_PARSE_BELOW = default
