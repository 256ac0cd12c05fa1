"""The 594-tree Ghzouli corpus runs without a crash and gives real findings; Nav2's trees are clean with Nav2's palette."""
import collections
import zipfile

import pytest

from treewright.bt.palette import Palette
from treewright.check import Severity, check_text
from treewright.fix import fix_all

from core_helpers import GHZOULI_ZIP, NAV2_PALETTE, NAV2_TREES

ZIP = GHZOULI_ZIP


@pytest.fixture(scope="module")
def corpus():
    z = zipfile.ZipFile(ZIP)
    return [(n, z.read(n).decode("utf-8", "replace")) for n in z.namelist() if n.endswith(".xml")]


def test_corpus_checks_without_crash_and_counts_are_real(corpus):
    counts = collections.Counter()
    by_file = {}
    for name, text in corpus:
        doc, diags = check_text(text)
        by_file[name] = diags
        counts.update(d.code for d in diags)
        for d in diags:  # every range lies inside the text
            assert 0 <= d.span.start <= d.span.end <= len(text)
    assert len(corpus) == 595  # 594 trees + one Atom feed that is not a tree
    # findings a reader can verify by eye in the sample files
    assert counts["BT012"] > 100  # v3 files (the BTGenBot set is v3)
    assert counts["BT030"] > 1000  # project-specific nodes with no palette given
    feed = next(n for n in by_file if "site_feed" in n)
    assert [d.code for d in by_file[feed]] == ["BT010"]
    mism = next(n for n in by_file if n.endswith("alexandrethm_mecatro-P17_old_examples_tree_big_robot.xml"))
    assert by_file[mism][0].code == "BT001" and "mismatch" in by_file[mism][0].message


def test_corpus_fix_all_never_adds_errors(corpus):
    for name, text in corpus[::7]:
        _doc, diags = check_text(text)
        before = sum(d.severity == Severity.ERROR for d in diags)
        r = fix_all(text)
        assert r.errors <= before, name


NAV2 = NAV2_TREES


@pytest.mark.parametrize("path", NAV2, ids=lambda p: p.rsplit("/", 1)[-1])
def test_nav2_trees_have_no_errors_with_nav2_palette(path):
    pal = Palette.from_files([NAV2_PALETTE])
    _doc, diags = check_text(open(path).read(), pal)
    assert [d for d in diags if d.severity == Severity.ERROR] == []
    # and without the palette, its Nav2-only nodes are reported
    _doc, bare = check_text(open(path).read())
    assert any(d.code == "BT030" for d in bare)
