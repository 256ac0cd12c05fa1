"""The order edit (gen/reorder.py, bt.edits.move_before): the branch holding the leaf that must act first
moves before the branch of the leaf that acted first, in their nearest common in-order control, as a
minimal text edit; hints it cannot apply give None."""
import pytest

from treewright.bt.document import element_children
from treewright.bt.edits import move_before
from treewright.bt.parse import parse_xml
from treewright.bt.text import apply_edits
from treewright.gen.verdict_edits import edit_by_verdict, reorder, trim

TREE = """<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- a comment that stays where it is -->
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Sequence name="job">
        <Go to="A"/>
        <Sequence name="at_b">
          <Go to="B"/>
          <Pick item="b"/> <!-- inline comment moves with its line -->
        </Sequence>
        <Go to="C"/>
      </Sequence>
      <Go to="Home"/>
    </Fallback>
  </BehaviorTree>
</root>
"""


def _hint(first, then):
    return {"first": "MainTree/" + first, "then": "MainTree/" + then}


def test_the_late_branch_moves_before_the_early_one_with_its_children_and_layout():
    # Go C acted before Pick b must: the branches are Sequence[1] (at_b) and Go[2] under job
    e = reorder(TREE, _hint("Fallback[0]/Sequence[0]/Go[2]", "Fallback[0]/Sequence[0]/Sequence[1]/Pick[1]"))
    assert e is not None and e.parent == "Sequence"
    assert e.moved == '<Go to="C"/>' and e.before == '<Sequence name="at_b">'
    lines = e.text.splitlines()
    assert lines[5:11] == ['        <Go to="A"/>', '        <Go to="C"/>', '        <Sequence name="at_b">',
                           '          <Go to="B"/>', '          <Pick item="b"/> <!-- inline comment moves with its line -->',
                           '        </Sequence>']
    assert sorted(lines) == sorted(TREE.splitlines())  # nothing rewritten, only moved
    # and the other way round: a whole subtree moves, re-indented to its new place
    e2 = reorder(TREE, _hint("Fallback[0]/Sequence[0]/Sequence[1]/Go[0]", "Fallback[0]/Sequence[0]/Go[0]"))
    assert e2 is not None and e2.text.splitlines()[5] == '        <Sequence name="at_b">'
    assert e2.text.splitlines()[9] == '        <Go to="A"/>'


@pytest.mark.parametrize("first,then", [
    ("Fallback[0]/Sequence[0]/Go[0]", "Fallback[0]/Sequence[0]/Go[2]"),  # already in that order
    ("Fallback[0]/Sequence[0]/Go[7]", "Fallback[0]/Sequence[0]/Go[0]"),  # no such child
    ("Fallback[0]/Sequence[0]/Pick[0]", "Fallback[0]/Sequence[0]/Go[0]"),  # the type does not match
    ("Fallback[0]/Sequence[0]", "Fallback[0]/Sequence[0]/Go[0]"),  # one inside the other
])
def test_hints_that_do_not_name_two_out_of_order_branches_give_none(first, then):
    assert reorder(TREE, _hint(first, then)) is None


def test_no_edit_under_a_control_whose_children_have_roles_or_run_together():
    for ctl in ("IfThenElse", "Parallel"):
        t = (f'<root BTCPP_format="4"><BehaviorTree ID="M"><{ctl}><A/><B/><C/></{ctl}></BehaviorTree></root>')
        assert reorder(t, {"first": f"M/{ctl}[0]/C[2]", "then": f"M/{ctl}[0]/A[0]"}) is None
    t = '<root BTCPP_format="4"><BehaviorTree ID="M"><ReactiveSequence><A/><B/></ReactiveSequence></BehaviorTree></root>'
    e = reorder(t, {"first": "M/ReactiveSequence[0]/B[1]", "then": "M/ReactiveSequence[0]/A[0]"})
    assert e is not None and "<ReactiveSequence><B/><A/></ReactiveSequence>" in e.text  # inline: moved as text


def test_paths_through_a_subtree_edit_the_subtree_definition():
    t = """<root BTCPP_format="4" main_tree_to_execute="M">
  <BehaviorTree ID="M">
    <Sequence>
      <SubTree ID="Leg"/>
      <Done/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Leg">
    <Sequence>
      <Second/>
      <First/>
    </Sequence>
  </BehaviorTree>
</root>"""
    e = reorder(t, {"first": "M/Sequence[0]/SubTree[0]/Leg/Sequence[0]/First[1]",
                    "then": "M/Sequence[0]/SubTree[0]/Leg/Sequence[0]/Second[0]"})
    assert e is not None and e.text.index("<First/>") < e.text.index("<Second/>")
    assert e.text.split('<BehaviorTree ID="Leg">')[0] == t.split('<BehaviorTree ID="Leg">')[0]  # M untouched
    assert reorder(t, {"first": "Other/Sequence[0]/A[0]", "then": "M/Sequence[0]/Done[1]"}) is None  # unknown tree
    assert reorder("<root><BehaviorTree", {"first": "M/A[0]", "then": "M/B[1]"}) is None  # malformed XML
    assert reorder(t, None) is None


def test_move_before_refuses_what_is_not_two_siblings():
    p = parse_xml(TREE)
    job = p.root.find(".//Sequence")
    a, at_b, c = element_children(job)
    with pytest.raises(ValueError):
        move_before(p, element_children(at_b)[0], a)
    with pytest.raises(ValueError):
        move_before(p, a, a)
    assert apply_edits(TREE, move_before(p, c, a)).count('<Go to="C"/>') == 1


SURPLUS = """<root BTCPP_format="4" main_tree_to_execute="M">
  <BehaviorTree ID="M">
    <Sequence>
      <Press label="R"/>
      <RetryUntilSuccessful num_attempts="-1">
        <Evaluate/>
      </RetryUntilSuccessful>
      <Press label="C"/>
      <RetryUntilSuccessful num_attempts="-1">
        <Evaluate/>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
</root>"""
NEEDED = ["M/Sequence[0]/Press[0]", "M/Sequence[0]/RetryUntilSuccessful[1]/Evaluate[0]", "M/Sequence[0]/Press[2]"]


def test_trim_removes_the_branch_that_acted_only_after_the_job_was_done():
    e = trim(SURPLUS, {"after": ["M/Sequence[0]/RetryUntilSuccessful[3]/Evaluate[0]"], "needed": NEEDED})
    assert e is not None and e.removed == '<RetryUntilSuccessful num_attempts="-1">' and e.parent == "Sequence"
    assert e.text.count("<Evaluate/>") == 1 and e.text.index('<Press label="C"/>') > e.text.index("<Evaluate/>")
    kept = SURPLUS.splitlines()
    assert e.text.splitlines() == kept[:8] + kept[11:]  # exactly the three lines of that branch went
    # the same dispatch from a seed's result
    seed = {"passed": False, "surplus": {"after": ["M/Sequence[0]/RetryUntilSuccessful[3]/Evaluate[0]"], "needed": NEEDED}}
    assert edit_by_verdict(SURPLUS, seed).text == e.text
    assert edit_by_verdict(SURPLUS, {"passed": False}) is None


def test_trim_keeps_a_branch_that_did_part_of_the_job_or_a_sequences_only_child():
    # the late leaf shares its branch with a needed one: nothing to remove without undoing the job
    t = ('<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence><Go/><Sequence><Press/><Wait/></Sequence>'
         '</Sequence></BehaviorTree></root>')
    e = trim(t, {"after": ["M/Sequence[0]/Sequence[1]/Wait[1]"], "needed": ["M/Sequence[0]/Go[0]", "M/Sequence[0]/Sequence[1]/Press[0]"]})
    assert e is not None and "<Sequence><Press/></Sequence>" in e.text  # only the Wait goes
    t1 = '<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence><Wait/></Sequence></BehaviorTree></root>'
    assert trim(t1, {"after": ["M/Sequence[0]/Wait[0]"], "needed": []}) is None  # a sequence needs a child
    t2 = '<root BTCPP_format="4"><BehaviorTree ID="M"><Fallback><Go/><Wait/></Fallback></BehaviorTree></root>'
    assert trim(t2, {"after": ["M/Fallback[0]/Wait[1]"], "needed": ["M/Fallback[0]/Go[0]"]}) is None  # not a sequence
    assert trim(SURPLUS, {"after": [], "needed": NEEDED}) is None and trim(SURPLUS, None) is None
