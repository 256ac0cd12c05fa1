"""Whatever the text (what typing produces: any prefix, any byte flip), check and fix-all answer and never raise."""

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from treewright.bt.palette import Palette
from treewright.bt.text import apply_edits
from treewright.check import check_text
from treewright.fix import fix_all

from core_helpers import NAV2, NAV2_PALETTE

FILES = sorted(str(p) for p in NAV2.glob("*.xml"))
TEXTS = [open(f).read() for f in FILES]
PALETTE = Palette.from_files([NAV2_PALETTE])
NOISE = st.text(alphabet=st.sampled_from(list('<>/="{}&;!-?[] \nabcXYZ_0123456789\'\x00é𝄞')), max_size=8)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(TEXTS) - 1), st.floats(0, 1), st.floats(0, 1), NOISE)
def test_random_edits_never_crash(i, a, b, noise):
    text = TEXTS[i]
    s, e = sorted((int(a * len(text)), int(b * len(text))))
    mutated = text[:s] + noise + text[e:]
    doc, diags = check_text(mutated, PALETTE)
    for d in diags:
        assert 0 <= d.span.start <= d.span.end <= len(mutated)
        for f in d.fixes:
            apply_edits(mutated, f.edits)  # every offered fix applies cleanly
    fix_all(mutated, PALETTE, profile="aggressive")


def test_every_prefix_of_a_real_tree():
    text = next(t for f, t in zip(FILES, TEXTS) if "navigate_w_replanning_time" in f)
    for n in range(0, len(text), 7):
        _doc, diags = check_text(text[:n], PALETTE)
        assert diags  # a cut tree is never silently fine...
    _doc, diags = check_text(text, PALETTE)
    assert not [d for d in diags if d.severity == 1]  # ...and the whole tree is


def test_a_chain_of_thousands_of_subtrees_is_checked_and_its_cycle_found():
    """T0 calls T1 ... calls T5000, which calls T0: no recursion limit, one BT301 on the closing call,
    its message naming the cycle's ends; without the closing call, no finding."""
    n = 5000
    chain = "".join(f'<BehaviorTree ID="T{k}"><SubTree ID="T{k + 1}"/></BehaviorTree>' for k in range(n))
    head = '<root BTCPP_format="4" main_tree_to_execute="T0">'
    text = head + chain + f'<BehaviorTree ID="T{n}"><SubTree ID="T0"/></BehaviorTree></root>'
    _doc, diags = check_text(text)
    assert [d.code for d in diags] == ["BT301"]
    msg = diags[0].message
    assert msg.startswith("Recursive SubTree: T0 -> T1 -> T2") and f"T{n} -> T0." in msg and "(4992 more)" in msg
    assert text[diags[0].span.start:diags[0].span.end] == "T0"
    assert text.rfind('ID="T0"') + 4 == diags[0].span.start
    _doc, diags = check_text(head + chain + f'<BehaviorTree ID="T{n}"><AlwaysSuccess/></BehaviorTree></root>')
    assert diags == []


def test_an_element_with_many_undeclared_attributes_gets_one_finding_each_up_to_the_cap():
    """Up to 1,000 attributes, each undeclared one is a BT100 at its own name; past that (lxml reads the
    values of an element in quadratic time), one BT006 says the ports were not checked."""
    from treewright.check.nodes import MAX_ATTRIBUTES

    def doc(n):
        attrs = " ".join(f'a{k}="{k}"' for k in range(n))
        return f'<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><AlwaysSuccess {attrs}/></BehaviorTree></root>'

    text = doc(MAX_ATTRIBUTES)
    _doc, diags = check_text(text)
    assert [d.code for d in diags] == ["BT100"] * MAX_ATTRIBUTES
    assert [text[d.span.start:d.span.end] for d in diags] == [f"a{k}" for k in range(MAX_ATTRIBUTES)]
    text = doc(100_000)
    _doc, diags = check_text(text)
    assert [d.code for d in diags] == ["BT006"] and "100,000 attributes" in diags[0].message
    assert text[diags[0].span.start:diags[0].span.end] == "AlwaysSuccess"
    sub = ('<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><SubTree ID="S" ' + " ".join(f'a{k}="{{a}}"' for k in range(5000))
           + '/></BehaviorTree><BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree></root>')
    _doc, diags = check_text(sub)
    assert [d.code for d in diags] == ["BT006"] and "remappings were not checked" in diags[0].message
