"""Each fix: the exact text it produces, and that it touches nothing outside its range."""
import pytest

from treewright.bt.palette import NodeModel, Palette
from treewright.bt.text import apply_edits
from treewright.check import Severity, check_text
from treewright.fix import fix_all

from core_helpers import v4

S = "    "

PAPER_BEFORE = """<root BTCPP_format="4">
<BehaviorTree>
<Sequence>
  <Fallback>
    <Sequence>
      <Action ID="moveToNewConfiguration"
              goal_pose="{goal_pose}" />
        <Sequence>
          <Action ID="CheckForTarget"
                  target="{target}" />
            <Fallback>
              <Sequence>
                <Action ID="ApproachTarget"
                        target="{target}" />
              </Sequence>
              <Action ID="MoveBack" />
            </Fallback>
        </Sequence>
    </Sequence>
      <Action ID="MoveBack" />
  </Fallback>
</Sequence>
</BehaviorTree>
</root>
"""
# The paper's diff (BTGenBot, section 5) applied; the paper prints one `"ApproachTarget"/>` without the blank
# that every other line keeps: removing an attribute keeps what follows it, so here it reads `" />` too.
PAPER_AFTER = """<root BTCPP_format="4">
<BehaviorTree>
<Sequence>
    <Sequence>
      <Action ID="moveToNewConfiguration" />
        <Sequence>
          <Action ID="CheckForTarget" />
              <Sequence>
                <Action ID="ApproachTarget" />
              </Sequence>
        </Sequence>
    </Sequence>
</Sequence>
</BehaviorTree>
</root>
"""


def test_paper_static_analysis_reproduces_the_paper_diff():
    pal = Palette("4", [NodeModel(n, "Action") for n in ("moveToNewConfiguration", "CheckForTarget", "ApproachTarget")])
    r = fix_all(PAPER_BEFORE, pal, profile="paper")
    assert r.text == PAPER_AFTER
    assert r.errors == 0


def test_paper_profile_drops_controls_left_empty_recursively(palette):
    text = v4(S + "<Sequence>\n      <IsReady/>\n      <Fallback>\n        <Sequence>\n          <Fly/>\n        </Sequence>\n      </Fallback>\n    </Sequence>")
    r = fix_all(text, palette, profile="paper")
    assert "<Fallback>" not in r.text and "Fly" not in r.text and r.text.count("<Sequence>") == 1
    assert r.errors == 0


def _fix(text, palette, code, title_start):
    _doc, diags = check_text(text, palette)
    d = next(d for d in diags if d.code == code)
    f = next(f for f in d.fixes if f.title.startswith(title_start))
    return apply_edits(text, f.edits)


@pytest.mark.parametrize(
    "code,title,before,after",
    [
        ("BT030", "Rename to MoveTo", '<moveTo x="1" y="2"/>', '<MoveTo x="1" y="2"/>'),
        ("BT030", "Rename to MoveTo", '<Action ID="moveTo" x="1" y="2"/>', '<Action ID="MoveTo" x="1" y="2"/>'),
        ("BT030", "Remove", "<Sequence>\n      <IsReady/>\n      <Fly/>\n    </Sequence>", "<Sequence>\n      <IsReady/>\n    </Sequence>"),
        ("BT100", "Rename to y", '<MoveTo x="1" Y="2"/>', '<MoveTo x="1" y="2"/>'),
        ("BT100", "Remove", '<MoveTo x="1" y="2" speed="3"/>', '<MoveTo x="1" y="2"/>'),
        ("BT101", "Add y", '<MoveTo x="1"/>', '<MoveTo x="1" y=""/>'),
        ("BT032", "Rename", "<SequenceStar><IsReady/></SequenceStar>", "<SequenceWithMemory><IsReady/></SequenceWithMemory>"),
        ("BT032", "Rewrite", '<BlackboardCheckString value_A="{mode}" value_B="auto" return_on_mismatch="SUCCESS"><IsReady/></BlackboardCheckString>',
         '<Precondition if="mode == \'auto\'" else="SUCCESS"><IsReady/></Precondition>'),
        ("BT110", "Rename", '<Parallel failure_threshold="1"><IsReady/></Parallel>', '<Parallel failure_count="1"><IsReady/></Parallel>'),
        ("BT103", "Add the closing", '<MoveTo x="{a" y="1"/>', '<MoveTo x="{a}" y="1"/>'),
        ("BT047", "Replace", "<Fallback>\n      <IsReady/>\n    </Fallback>", "      <IsReady/>"),
        ("BT041", "Remove", "<Sequence>\n      <IsReady/>\n      <Fallback/>\n    </Sequence>", "<Sequence>\n      <IsReady/>\n    </Sequence>"),
    ],
)
def test_fix(code, title, before, after, palette):
    text = v4(S + before)
    out = _fix(text, palette, code, title)
    expected = v4(S + after) if not after.startswith(" ") else v4(after)
    assert out == expected


def test_add_format_and_main_tree():
    text = '<root>\n  <!-- keep me -->\n  <BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>\n</root>\n'
    r = fix_all(text)
    assert r.text == '<root BTCPP_format="4" main_tree_to_execute="A">\n  <!-- keep me -->\n  <BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>\n</root>\n'
    assert not r.diagnostics


def test_main_tree_chosen_only_when_unambiguous():
    text = '<root BTCPP_format="4"><BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree><BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>'
    assert 'main_tree_to_execute="A"' in fix_all(text).text
    text2 = '<root BTCPP_format="4"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree><BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>'
    r = fix_all(text2)
    assert r.text == text2 and r.errors == 1


V3 = """<root main_tree_to_execute="Main">
  <!-- v3 tree, as in the BTGenBot set -->
  <BehaviorTree ID="Main">
    <SequenceStar name="root">
      <Parallel success_threshold="2" failure_threshold="1">
        <Action ID="Scan"/>
        <Action ID="Listen"/>
      </Parallel>
      <BlackboardCheckInt value_A="{battery}" value_B="20" return_on_mismatch="FAILURE">
        <Control ID="SequenceStar">
          <RetryUntilSuccesful num_attempts="3">
            <Action ID="Dock"/>
          </RetryUntilSuccesful>
        </Control>
      </BlackboardCheckInt>
      <SubTree ID="Report" target="goal"/>
      <SubTreePlus ID="Report" __autoremap="true"/>
      <SubTree ID="Report" __shared_blackboard="true"/>
    </SequenceStar>
  </BehaviorTree>
  <BehaviorTree ID="Report">
    <Action ID="Say" text="{target}"/>
  </BehaviorTree>
</root>
"""
V4 = """<root main_tree_to_execute="Main" BTCPP_format="4">
  <!-- v3 tree, as in the BTGenBot set -->
  <BehaviorTree ID="Main">
    <SequenceWithMemory name="root">
      <Parallel success_count="2" failure_count="1">
        <Action ID="Scan"/>
        <Action ID="Listen"/>
      </Parallel>
      <Precondition if="battery == 20" else="FAILURE">
        <Control ID="SequenceWithMemory">
          <RetryUntilSuccessful num_attempts="3">
            <Action ID="Dock"/>
          </RetryUntilSuccessful>
        </Control>
      </Precondition>
      <SubTree ID="Report" target="{goal}"/>
      <SubTree ID="Report" _autoremap="true"/>
      <SubTree ID="Report" _autoremap="true"/>
    </SequenceWithMemory>
  </BehaviorTree>
  <BehaviorTree ID="Report">
    <Action ID="Say" text="{target}"/>
  </BehaviorTree>
</root>
"""


def test_migrate_v3_to_v4_beyond_btcpp_converter():
    pal = Palette("4", [NodeModel(n, "Action") for n in ("Scan", "Listen", "Dock")] + [NodeModel("Say", "Action", {"text": __import__("treewright.bt.palette", fromlist=["PortModel"]).PortModel("text", "input")})])
    r = fix_all(V3, pal)
    assert r.text == V4
    assert r.errors == 0, [(d.code, d.message) for d in r.diagnostics]


def test_safe_profile_never_deletes_unknown_nodes(palette):
    text = v4(S + "<Sequence><IsReady/><Teleport/></Sequence>")
    r = fix_all(text, palette)
    assert "<Teleport/>" in r.text and r.errors == 1
    r2 = fix_all(text, palette, profile="aggressive")
    assert "Teleport" not in r2.text and r2.errors == 0


def test_only_limits_the_codes(palette):
    text = v4(S + '<Sequence><moveTo x="1" y="2"/><SequenceStar><IsReady/></SequenceStar></Sequence>')
    r = fix_all(text, palette, only=["BT032"])
    assert "<moveTo" in r.text and "SequenceWithMemory" in r.text


def test_edits_keep_everything_outside_their_range(palette):
    text = v4(S + '<!-- a comment --><Sequence>\n\t<moveTo   x="1"\ty="2" />  <!-- keep -->\n    </Sequence>')
    out = _fix(text, palette, "BT030", "Rename to MoveTo")
    assert out == text.replace("<moveTo", "<MoveTo")


def test_fix_all_keeps_the_good_fixes_of_a_round_that_raised_the_error_count():
    """moveTo x/y renamed MoveTo fixes an error; moveTo z/w/v renamed MoveTo trades one error for three
    (undeclared z, w and v), so the round of all 80 renames raises the count. With 40 of each
    interleaved, fix-all must apply the 40 good renames in a few rounds (not one per round), leave the
    40 bad ones as they are, and never raise the error count."""
    from treewright.bt.palette import PortModel

    pal = Palette("4", [NodeModel("MoveTo", "Action", {"x": PortModel("x", "input", "double"), "y": PortModel("y", "input", "double")})])
    good, bad = '<moveTo x="1" y="2"/>', '<moveTo z="1" w="2" v="3"/>'
    text = v4("<Sequence>" + (good + bad) * 40 + "</Sequence>")
    _doc, before = check_text(text, pal)
    assert sum(d.severity == Severity.ERROR for d in before) == 80
    result = fix_all(text, pal)
    assert result.text == text.replace(good, '<MoveTo x="1" y="2"/>')
    assert result.errors == 40 and len(result.applied) == 40 and result.rounds <= 3
