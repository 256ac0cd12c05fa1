"""Whatever the text (what typing produces: any prefix, any byte flip), check and fix-all answer and never raise."""
import glob

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from treewright.bt.palette import Palette
from treewright.bt.text import apply_edits
from treewright.check import check_text
from treewright.fix import fix_all

FILES = sorted(glob.glob("../shared/data/nav2/*.xml"))
TEXTS = [open(f).read() for f in FILES]
PALETTE = Palette.from_files(["../shared/data/nav2/nav2_tree_nodes.xml"])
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
