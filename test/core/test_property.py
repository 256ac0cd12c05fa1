"""Property: on mutated real trees, fix-all never breaks well-formedness and never raises the error count."""
import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from lxml import etree

from treewright.bt.palette import Palette
from treewright.check import check_text, error_count
from treewright.fix import fix_all

from core_helpers import NAV2_PALETTE, NAV2_TREES

NAV2 = NAV2_TREES
PALETTE = Palette.from_files([NAV2_PALETTE])
SEEDS = [open(f).read() for f in NAV2]
NAMES = ["moveTo", "Sequence", "SequenceStar", "Fallback", "Inverter", "Teleport", "RetryUntilSuccesful", "IfThenElse", "ComputePathToPose", "Parallel"]
ATTRS = ["goal", "num_attempts", "success_threshold", "x", "__shared_blackboard", "ID", "BTCPP_format"]


def mutate(text: str, rnd: random.Random) -> str:
    root = etree.fromstring(text.encode())
    nodes = [e for e in root.iter(etree.Element) if e is not root]
    for _ in range(rnd.randint(1, 4)):
        el = rnd.choice(nodes)
        op = rnd.randrange(6)
        if op == 0:
            el.tag = rnd.choice(NAMES)
        elif op == 1:
            el.set(rnd.choice(ATTRS), rnd.choice(["3", "{x}", "{bad", "true", "-9", ""]))
        elif op == 2 and el.getparent() is not None and el.getparent() is not root:
            el.getparent().remove(el)
            nodes = [e for e in root.iter(etree.Element) if e is not root]
        elif op == 3:
            etree.SubElement(el, rnd.choice(NAMES))
        elif op == 4 and el.attrib:
            del el.attrib[rnd.choice(list(el.attrib))]
        elif op == 5:
            el.insert(0, etree.Comment(" note "))
    return etree.tostring(root, encoding="unicode")


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(SEEDS) - 1), st.randoms(use_true_random=False), st.sampled_from(["safe", "paper", "aggressive"]))
def test_fix_all_keeps_xml_well_formed_and_never_adds_errors(i, rnd, profile):
    text = mutate(SEEDS[i], rnd)
    _doc, before = check_text(text, PALETTE)
    r = fix_all(text, PALETTE, profile=profile)
    etree.fromstring(r.text.encode())  # still well-formed
    assert r.errors <= error_count(before)
    if profile == "safe":  # safe fixes never delete nodes, so every comment survives
        assert r.text.count("<!--") == text.count("<!--")


@settings(max_examples=300, deadline=None)
@given(st.lists(st.lists(st.tuples(st.integers(0, 60), st.integers(0, 8)), min_size=1, max_size=3), max_size=25))
def test_a_round_takes_the_same_fixes_as_comparing_every_pair(fixes):
    """fix-all's round keeps its taken ranges sorted (bisect); it must choose exactly what comparing each
    edit with every taken one chooses: in text order, each fix whose ranges meet no taken range."""
    from treewright.bt.text import TextEdit
    from treewright.check import Diagnostic, Fix, Severity
    from treewright.bt.text import Span
    from treewright.fix.fixall import _apply_round, _overlaps

    text = "".join(chr(97 + i % 26) for i in range(80))
    chosen = []
    for n, spans in enumerate(fixes):
        edits = []
        for start, length in spans:  # edits of one fix never overlap each other
            end = start + length
            if all(not _overlaps((start, end), (e.start, e.end)) for e in edits):
                edits.append(TextEdit(start, end, f"<{n}>"))
        chosen.append((Diagnostic("BT030", Severity.ERROR, "m", Span(0, 0), []), Fix(f"fix {n}", edits, True, "rename")))
    taken, expected = [], []
    for d, f in sorted(chosen, key=lambda df: min(e.start for e in df[1].edits)):
        spans = [(e.start, e.end) for e in f.edits]
        if any(_overlaps(s, t) for s in spans for t in taken):
            continue
        taken.extend(spans)
        expected.append(f"{d.code}: {f.title}")
    new_text, taken = _apply_round(text, chosen)
    titles = [f"{d.code}: {f.title}" for d, f in taken]
    assert titles == expected
    assert len(new_text) == len(text) + sum(len(e.new_text) - (e.end - e.start) for d, f in chosen
                                             if f"{d.code}: {f.title}" in titles for e in f.edits)
