"""The validator on real trees (issue 12): the real-world corpus of test/data/realworld (BehaviorTree.CPP
4.10's examples and unit-test trees, navigation2's trees and test trees) judged by Treewright and by
BehaviorTree.CPP (behaviortreepy 4.8 in a child process, or the 4.10 unit test's assertion, or a
recorded override with its reason), as test/core/realworld_corpus.py does; the table of
docs/corpus-findings.md comes from the same run."""
import pytest

import realworld_corpus as R

#: at least this share of the files must get BT.CPP's verdict
AGREEMENT = 0.98
#: the files where Treewright and BT.CPP still disagree, and why: the program's C++ decides, and the
#: palette cannot say it. A new disagreement fails the test; a fixed one may leave this list.
KNOWN = {
    # BT.CPP refuses Cat::Ptr -> Dog::Ptr because this test registers no polymorphic cast; Treewright
    # cannot see registerPolymorphicCast and warns (BT105) that BT.CPP needs one
    "btcpp/tests__gtest_polymorphic_ports__L435.xml",
    # the test's own convertFromString<TestPoint> refuses "1.5" ("invalid TestPoint format, expected
    # 'x;y'"): an application type's format is not in the palette
    "btcpp/tests__gtest_port_type_rules__L995.xml",
}


@pytest.fixture(scope="module")
def corpus():
    return R.run()


def test_no_traceback(corpus):
    assert corpus["crashes"] == {}, "\n".join(corpus["crashes"].values())


def test_agreement_with_btcpp(corpus):
    files = corpus["files"]
    assert len(files) == len(R.corpus_files()) >= 500
    diff = {rel: (o, t, why, codes) for rel, (o, t, why, codes) in files.items() if o != t}
    agree = len(files) - len(diff)
    shown = "\n".join(f"{rel}: treewright={'error' if o else 'ok'} btcpp={'error' if t else 'ok'} {codes} [{why}]"
                      for rel, (o, t, why, codes) in sorted(diff.items()))
    assert agree >= AGREEMENT * len(files), f"{agree}/{len(files)} agree:\n{shown}"
    assert set(diff) <= KNOWN, f"new disagreements:\n{shown}"


def test_every_nav2_shipped_tree_is_clean_with_nav2s_palette(corpus):
    shipped = [rel for rel in R.corpus_files() if (R.HERE / rel).parent == R.NAV2_SHIPPED]
    assert len(shipped) >= 15
    for rel in shipped:
        assert R.NAV2_PALETTE in R.palette_files(rel)
        ours, _theirs, why, codes = corpus["files"][rel]
        assert not ours, (rel, codes)
        assert why == "BT.CPP 4.8 loads it", (rel, why)


def test_an_abort_is_no_verdict(corpus):
    """BT.CPP's ~Tree runs the _onHalted scripts of a tree never ticked; one that throws (_onHalted="B=69",
    B missing) ends the process in std::terminate after createTree succeeded: the oracle keeps its trees,
    so such files get BT.CPP's real verdict."""
    for rel in ["btcpp/tests__gtest_preconditions__L449.xml", "btcpp/tests__gtest_postconditions__L68.xml",
                "btcpp/tests__gtest_parallel__L540.xml"]:
        assert corpus["files"][rel][1:3] == (False, "BT.CPP 4.8 loads it"), rel
    assert not any("aborted" in why or "ended before" in why for _o, _t, why, _c in corpus["files"].values())


def test_overrides_say_why():
    for rel, e in R.EXPECTED["files"].items():
        if "override" in e:
            assert e["override"]["verdict"] in ("ok", "error") and len(e["override"]["why"]) > 40, rel
            assert e.get("test_throws"), rel  # only a test's assertion is ever overridden
