"""Parsing with positions, and bad input handled safely."""
import time
import tracemalloc

from treewright.bt.parse import parse_xml
from treewright.bt.scan import scan_tags
from treewright.check import check_text


def test_positions_of_elements_and_attributes_on_multiline_tags():
    text = '<root BTCPP_format="4">\n  <!-- <Fake a="1"/> -->\n  <BehaviorTree ID="M">\n    <MoveTo\n      x="1"\n      y=\'2\'/>\n  </BehaviorTree>\n</root>'
    p = parse_xml(text)
    assert p.problem is None
    move = p.root.find("BehaviorTree/MoveTo")
    pos = p.pos(move)
    assert text[pos.start : pos.start + 7] == "<MoveTo"
    assert text[pos.name_span.start : pos.name_span.end] == "MoveTo"
    ax = p.attr_pos(move, "x")
    assert text[ax.name_span.start : ax.name_span.end] == "x"
    assert text[ax.value_span.start : ax.value_span.end] == "1"
    assert p.index.position(ax.value_span.start) == (4, 9)
    ay = p.attr_pos(move, "y")
    assert text[ay.value_span.start : ay.value_span.end] == "2"
    tree = p.root.find("BehaviorTree")
    tp = p.pos(tree)
    assert text[tp.end_tag.start : tp.end_tag.end] == "</BehaviorTree>"


def test_cdata_and_processing_instructions_do_not_shift_the_mapping():
    text = '<?xml version="1.0" encoding="ISO-8859-1"?>\n<root><?pi <x/> ?><BehaviorTree ID="a"><Script code="a &lt; b &amp;&amp; c > d"/></BehaviorTree><![CDATA[<Fake/>]]><TreeNodesModel/></root>'
    p = parse_xml(text)
    assert p.problem is None
    tnm = p.root.find("TreeNodesModel")
    assert text[p.pos(tnm).name_span.start :].startswith("TreeNodesModel")


def test_syntax_error_has_a_position():
    text = '<root BTCPP_format="4">\n  <BehaviorTree ID="M">\n    <Sequence>\n  </BehaviorTree>\n</root>'
    _doc, diags = check_text(text)
    assert [d.code for d in diags] == ["BT001"]
    assert "mismatch" in diags[0].message
    assert _doc.parsed.index.position(diags[0].span.start)[0] == 3


def test_scanner_tolerates_broken_text():
    text = '<root><BehaviorTree ID="x"><Seq'
    tags = scan_tags(text)  # a start tag being typed is a tag (childless) for the editor
    assert [t.name for t in tags] == ["root", "BehaviorTree", "Seq"]
    assert tags[2].self_closing and tags[2].parent == 1 and tags[2].start_tag_end == len(text)
    assert tags[1].end_tag is None
    tags = scan_tags('<root><A x="1" y="unterminated></root>')
    assert tags[0].name == "root" and tags[1].name == "A"


def _only(text):
    doc, diags = check_text(text)
    assert len(diags) == 1, [d.message for d in diags]
    return diags[0]


def test_empty_and_blank_files():
    for t in ("", "   \n\t"):
        d = _only(t)
        assert d.code == "BT001" and "empty" in d.message


def test_binary_garbage():
    d = _only(bytes(range(256)).decode("latin-1") * 10)
    assert d.code == "BT001"


def test_fifty_megabytes_is_refused_quickly_and_cheaply():
    big = '<root BTCPP_format="4">' + "<!-- padding -->" * (50 * 1024 * 1024 // 16) + "</root>"
    tracemalloc.start()
    t0 = time.perf_counter()
    d = _only(big)
    elapsed = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert d.code == "BT005" and "up to 20 MiB (20,971,520 bytes)" in d.message
    assert elapsed < 5 and peak < 200 * 1024 * 1024  # bounds, not a benchmark: it never parses the file


def test_nesting_100000_deep():
    deep = '<root BTCPP_format="4"><BehaviorTree ID="M">' + "<Inverter>" * 100_000 + "<AlwaysSuccess/>" + "</Inverter>" * 100_000 + "</BehaviorTree></root>"
    d = _only(deep)
    assert d.code == "BT004" and "256" in d.message


def test_billion_laughs_is_refused_without_expansion():
    lol = '<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol">' + "".join(
        f'<!ENTITY lol{i} "{("&lol" + (str(i - 1) if i > 1 else "") + ";") * 10}">' for i in range(1, 10)
    ) + ']>\n<root BTCPP_format="4"><BehaviorTree ID="M"><Script code="&lol9;"/></BehaviorTree></root>'
    t0 = time.perf_counter()
    d = _only(lol)
    assert time.perf_counter() - t0 < 2
    assert d.code == "BT002" and "DOCTYPE" in d.message


def test_external_entity_is_never_read(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET")
    text = f'<!DOCTYPE root [<!ENTITY x SYSTEM "file://{secret}">]><root BTCPP_format="4"><BehaviorTree ID="M"><Script code="&x;"/></BehaviorTree></root>'
    doc, diags = check_text(text)
    assert [d.code for d in diags] == ["BT002"]
    assert "TOP-SECRET" not in repr(diags) and doc.root is None


def test_undefined_entity_reference_is_kept_as_text_not_a_lookup():
    """tinyxml2 keeps an unknown entity as it is (BT.CPP loads the file): a BT007 warning, the text
    stays "&ext;" (never expanded), and the rest is checked (here: the script)."""
    doc, diags = check_text('<root BTCPP_format="4"><BehaviorTree ID="M"><Script code="&ext;"/></BehaviorTree></root>')
    w = next(d for d in diags if d.code == "BT007")
    assert w.severity.name == "WARNING" and "&ext;" in w.message and "&amp;ext;" in w.message
    assert doc.root is not None and next(doc.root.iter("Script")).get("code") == "&ext;"
    assert any(d.code == "BT107" for d in diags)


def test_scanner_has_no_catastrophic_backtracking():
    """An unfinished start tag with many attributes (what typing produces) used to take exponential time."""
    import subprocess
    import sys

    code = (
        "from treewright.bt.parse import parse_xml\nfrom treewright.bt.scan import scan_tags\n"
        "t = '<root a=\"1\" ' + ' '.join(f'b{i}=\"{i}\"' for i in range(60)) + ' c'\n"
        "scan_tags(t); parse_xml(t); scan_tags('<a b=\"' + 'x' * 200000)\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=20)  # exponential would never finish


def _big_document(seed: int, minified: bool, tags_in_misc: bool = True) -> str:
    """A few thousand elements with everything that can fool a tag counter: comments holding tags,
    CDATA holding tags, processing instructions, start tags over several lines, '>' in values."""
    import random

    rnd = random.Random(seed)
    parts = ['<?xml version="1.0"?>\n<root BTCPP_format="4">']
    for t in range(6):
        parts.append(f'<BehaviorTree ID="T{t}"><Sequence>')
        for k in range(700):
            r = rnd.random()
            fake = '<Fake a="1"/> </Sequence>' if tags_in_misc else "a - b ? ] >"
            if r < 0.05:
                parts.append(f"<!-- {fake} -->")
            elif r < 0.08:
                parts.append(f"<?pi {fake} ?>")
            elif r < 0.10:
                parts.append(f'<Script code="x := 1"><![CDATA[ {fake} ]]></Script>')
            elif r < 0.30:
                parts.append(f'<Precondition\n   if="a > {k}"\n   else="FAILURE"><AlwaysSuccess/></Precondition>')
            else:
                parts.append(f'<SetBlackboard value="{k}" output_key="k{k}" />')
        parts.append("</Sequence></BehaviorTree>")
    parts.append("</root>\n")
    return ("" if minified else "\n").join(parts)


def test_far_positions_found_by_counting_match_a_full_scan():
    """Far into a big file, start tags are found by counting ('<' less '</' per block) rather than by a
    scan from the top: every element, asked for in any order, must land where a full scan puts it."""
    import random

    for seed, minified, tags_in_misc in ((1, False, True), (2, True, True), (3, False, False), (4, True, False)):
        text = _big_document(seed, minified, tags_in_misc)
        ref = [t for t in scan_tags(text)]
        p = parse_xml(text)
        assert p.problem is None and len(text) > 5 * 32768
        els = p.elements
        assert len(els) == len(ref)
        order = list(range(len(els)))
        random.Random(seed).shuffle(order)
        for i in order[:400] + sorted(order[400:800]):
            el = els[i]
            if i % 2:
                p.hint(el, i)  # as the checker does while it walks
            pos = p.pos(el)
            assert (pos.start, pos.name) == (ref[i].start, el.tag), i
            if not pos.self_closing:
                assert pos.end_tag == ref[i].end_tag
        # and from a fresh parse, after many jumps, the one-go listing agrees too
        q = parse_xml(text)
        for i in sorted(order[:600]):
            assert q.pos(q.elements[i]).start == ref[i].start
        assert q._all_starts() == [r.start for r in ref]


def test_end_tags_of_many_nested_big_elements_are_found_in_linear_time():
    """Findings on 60 nested elements that each hold the same 20,000 leaves: scanning each one's content
    for its end tag would read the text 60 times; past twice the text, one scan lists every end tag.
    Both ways must give the end tags a full scan gives."""
    depth = 60
    leaves = "\n".join("<AlwaysSuccess/>" for _ in range(20000))
    text = ('<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M">' + "<Fallback>" * depth
            + "<Sequence>" + leaves + "</Sequence>" + "</Fallback>" * depth + "</BehaviorTree></root>")
    ref = scan_tags(text)
    doc, diags = check_text(text)
    assert [d.code for d in diags] == ["BT047"] * depth  # each Fallback has one child
    p = doc.parsed
    assert p._table is not None  # the one-scan listing was needed
    for i in range(2, 2 + depth + 1):  # every Fallback and the Sequence
        assert p.pos(p.elements[i]).end_tag == ref[i].end_tag
    from treewright.fix import fix_all

    result = fix_all(text)  # unwraps all 60 in one round: their edits touch but do not overlap
    assert result.text.count("<Fallback>") == 0 and result.text.count("<AlwaysSuccess/>") == 20000
    assert result.rounds <= 2 and not result.diagnostics


def test_the_palette_reader_reads_the_scan_as_it_reads_lxml():
    """bt.palette.models_from_tree_nodes_model gives the same models from lxml's <TreeNodesModel> and from the
    tolerant scan's (bt.scan.ScannedElement): references, blanks in values, CDATA, comments, required spellings."""
    from pathlib import Path

    from treewright.bt.palette import models_from_tree_nodes_model
    from treewright.bt.scan import ScannedElement

    repo = Path(__file__).resolve().parents[2]
    texts = [p.read_text(encoding="utf-8") for p in
             sorted((repo / "tasks").glob("*/palette.xml")) + [repo / "test" / "data" / "nav2" / "nav2_tree_nodes.xml"]]
    texts.append('<root BTCPP_format="4"><TreeNodesModel>\r\n'
                 '<Action ID="A&amp;B"><input_port name="p" type="vector&lt;int&gt;" default="a\r\nb\tc&#10;d">x &amp;\r\n'
                 ' y<!--c--> z</input_port><input_port name="q" required="1">&foo; <![CDATA[<cd>]]> tail</input_port>'
                 '<input_port name="r" required="true" default="1"/><output_port name="s" required="TRUE"/>'
                 '<description>says &quot;hi&quot;</description><MetadataFields><Metadata a="b"/></MetadataFields>'
                 '<odd/></Action><Condition name="ByName"/><Control/></TreeNodesModel></root>')
    for text in texts:
        root = parse_xml(text).root
        lxml_models = [m for t in root.iter("TreeNodesModel") for m in models_from_tree_nodes_model(t, "document")]
        tags = scan_tags(text)
        scanned = [m for i, t in enumerate(tags) if t.name == "TreeNodesModel"
                   for m in models_from_tree_nodes_model(ScannedElement(text, tags, i), "document")]
        assert lxml_models and scanned == lxml_models
    a = scanned[0]
    assert (a.name, a.ports["p"].default, a.ports["q"].required, a.ports["r"].required) == ("A&B", "a b c\nd", True, False)
