"""Each rule: a tree that triggers it (with the range it names) and a close one that does not."""
import pytest

from treewright.check import Severity, check_text

from core_helpers import NAV2_PALETTE, v4

S = "    "
CASES = [
    # code, bad document, good document, text the range must cover
    ("BT010", "<Root><BehaviorTree ID='M'><AlwaysSuccess/></BehaviorTree></Root>", v4(S + "<AlwaysSuccess/>"), "Root"),
    ("BT011", '<root main_tree_to_execute="M"><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>', v4(S + "<AlwaysSuccess/>"), "root"),
    ("BT012", '<root BTCPP_format="3"><BehaviorTree ID="M"><SequenceStar><AlwaysSuccess/></SequenceStar></BehaviorTree></root>', v4(S + "<SequenceWithMemory><AlwaysSuccess/></SequenceWithMemory>"), "root"),
    ("BT013", '<root BTCPP_format="5"><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>', v4(S + "<AlwaysSuccess/>"), "5"),
    ("BT014", '<root BTCPP_format="4"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree><BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree><BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>', "root"),
    ("BT015", v4(S + "<AlwaysSuccess/>", ' main_tree_to_execute="Mian"'), v4(S + "<AlwaysSuccess/>"), "Mian"),
    ("BT016", '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel/><TreeNodesModel/><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel/><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>', "TreeNodesModel"),
    ("BT017", '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviourTree/><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>', v4(S + "<AlwaysSuccess/>"), "BehaviourTree"),
    ("BT020", '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree><BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>', "BehaviorTree"),
    ("BT021", '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree><BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>', "A"),
    ("BT022", v4(S + "<AlwaysSuccess/><AlwaysFailure/>"), v4(S + "<Sequence><AlwaysSuccess/><AlwaysFailure/></Sequence>"), "BehaviorTree"),
    ("BT023", '<root BTCPP_format="4" main_tree_to_execute="Sequence"><BehaviorTree ID="Sequence"><AlwaysSuccess/></BehaviorTree></root>', v4(S + "<AlwaysSuccess/>"), "Sequence"),
    ("BT030", v4(S + "<Sequence><FlyTo/></Sequence>"), v4(S + "<Sequence><IsReady/></Sequence>"), "FlyTo"),
    ("BT031", v4(S + '<Sequence><Action name="x"/></Sequence>'), v4(S + '<Sequence><Action ID="IsReady"/></Sequence>'), "Action"),
    ("BT032", v4(S + "<SequenceStar><IsReady/></SequenceStar>"), v4(S + "<SequenceWithMemory><IsReady/></SequenceWithMemory>"), "SequenceStar"),
    ("BT032", v4(S + '<RetryUntilSuccesful num_attempts="3"><IsReady/></RetryUntilSuccesful>'), v4(S + '<RetryUntilSuccessful num_attempts="3"><IsReady/></RetryUntilSuccessful>'), "RetryUntilSuccesful"),
    ("BT032", v4(S + '<Control ID="SequenceStar"><IsReady/></Control>'), v4(S + '<Control ID="SequenceWithMemory"><IsReady/></Control>'), "SequenceStar"),
    ("BT032", v4(S + '<BlackboardCheckInt value_A="{a}" value_B="1"><IsReady/></BlackboardCheckInt>'), v4(S + '<Precondition if="a == 1"><IsReady/></Precondition>'), "BlackboardCheckInt"),
    ("BT033", v4(S + '<Condition ID="MoveTo" x="1" y="2"/>'), v4(S + '<Action ID="MoveTo" x="1" y="2"/>'), "Condition"),
    ("BT034", '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><Sub/></BehaviorTree><BehaviorTree ID="Sub"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><SubTree ID="Sub"/></BehaviorTree><BehaviorTree ID="Sub"><AlwaysSuccess/></BehaviorTree></root>', "Sub"),
    ("BT040", v4(S + "<Inverter><IsReady/><IsReady/></Inverter>"), v4(S + "<Inverter><IsReady/></Inverter>"), "Inverter"),
    ("BT040", v4(S + "<Sequence><ForceSuccess/></Sequence>"), v4(S + "<Sequence><ForceSuccess><IsReady/></ForceSuccess></Sequence>"), "ForceSuccess"),
    ("BT041", v4(S + "<Sequence><IsReady/><Fallback></Fallback></Sequence>"), v4(S + "<Sequence><IsReady/><Fallback><IsReady/><IsReady/></Fallback></Sequence>"), "Fallback"),
    ("BT042", v4(S + "<IsReady><IsReady/></IsReady>"), v4(S + "<Sequence><IsReady/></Sequence>"), "IsReady"),
    ("BT043", v4(S + "<IfThenElse><IsReady/></IfThenElse>"), v4(S + "<IfThenElse><IsReady/><IsReady/></IfThenElse>"), "IfThenElse"),
    ("BT043", v4(S + "<WhileDoElse><IsReady/><IsReady/><IsReady/><IsReady/></WhileDoElse>"), v4(S + "<WhileDoElse><IsReady/><IsReady/><IsReady/></WhileDoElse>"), "WhileDoElse"),
    ("BT043", v4(S + '<Switch2 variable="{v}" case_1="a" case_2="b"><IsReady/><IsReady/></Switch2>'), v4(S + '<Sequence><Script code="v:=1"/><Switch2 variable="{v}" case_1="a" case_2="b"><IsReady/><IsReady/><IsReady/></Switch2></Sequence>'), "Switch2"),
    ("BT043", v4(S + "<TryCatch><IsReady/></TryCatch>"), v4(S + "<TryCatch><IsReady/><IsReady/></TryCatch>"), "TryCatch"),
    ("BT046", v4(S + '<Parallel success_count="3"><IsReady/><IsReady/></Parallel>'), v4(S + '<Parallel success_count="2"><IsReady/><IsReady/></Parallel>'), "3"),
    ("BT046", v4(S + '<Parallel failure_count="-4"><IsReady/><IsReady/></Parallel>'), v4(S + '<Parallel failure_count="-1"><IsReady/><IsReady/></Parallel>'), "-4"),
    ("BT047", v4(S + "<Fallback><IsReady/></Fallback>"), v4(S + "<Fallback><IsReady/><IsReady/></Fallback>"), "Fallback"),
    ("BT100", v4(S + '<MoveTo x="1" y="2" z="3"/>'), v4(S + '<MoveTo x="1" y="2" name="z"/>'), "z"),
    ("BT101", v4(S + '<MoveTo x="1"/>'), v4(S + '<MoveTo x="1" y="{y}"/>').replace("<MoveTo", '<Sequence><Script code="y:=2"/><MoveTo', 1).replace("/>\n  </Beh", "/></Sequence>\n  </Beh"), "MoveTo"),
    ("BT101", v4(S + "<RetryUntilSuccessful><IsReady/></RetryUntilSuccessful>"), v4(S + '<RetryUntilSuccessful num_attempts="2"><IsReady/></RetryUntilSuccessful>'), "RetryUntilSuccessful"),
    ("BT102", v4(S + '<Repeat num_cycles="three"><IsReady/></Repeat>'), v4(S + '<Repeat num_cycles="3"><IsReady/></Repeat>'), "three"),
    ("BT102", v4(S + '<MoveTo x="1,5" y="2"/>'), v4(S + '<MoveTo x="1.5" y="2"/>'), "1,5"),
    ("BT102", v4(S + '<Timeout msec="-5"><IsReady/></Timeout>'), v4(S + '<Timeout msec="5"><IsReady/></Timeout>'), "-5"),
    ("BT103", v4(S + '<Sequence><Pick grasp="{g}"/><MoveTo x="{g" y="1"/></Sequence>'), v4(S + '<Sequence><Pick grasp="{g}"/><MoveTo x="{g}" y="1"/></Sequence>'), "{g"),
    ("BT104", v4(S + '<MoveTo x="{goal_x}" y="1"/>'), v4(S + '<Sequence><SetBlackboard value="3" output_key="goal_x"/><MoveTo x="{goal_x}" y="1"/></Sequence>'), "{goal_x}"),
    ("BT105", v4(S + '<Sequence><Script code="v:=1"/><Count n="{v}"/><Repeat num_cycles="{v}"><Timeout msec="{v}"><IsReady/></Timeout></Repeat></Sequence>'),
     v4(S + '<Sequence><Script code="v:=1"/><Count n="{v}"/><Repeat num_cycles="{v}"><IsReady/></Repeat></Sequence>'), "{v}"),
    ("BT106", v4(S + '<Pick grasp="g"/>'), v4(S + '<Pick grasp="{g}"/>'), "g"),
    ("BT110", v4(S + '<Parallel success_threshold="1"><IsReady/></Parallel>'), v4(S + '<Parallel success_count="1"><IsReady/></Parallel>'), "success_threshold"),
    ("BT110", '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><SubTree ID="S" __shared_blackboard="true"/></BehaviorTree><BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><SubTree ID="S" _autoremap="true"/></BehaviorTree><BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree></root>', "__shared_blackboard"),
    ("BT200", '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><Action ID="Go To"/></TreeNodesModel><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><Action ID="GoTo"/></TreeNodesModel><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>', "Go To"),
    ("BT200", '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><Action ID="GoTo"><input_port name="2d"/></Action></TreeNodesModel><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><Action ID="GoTo"><input_port name="d2"/></Action></TreeNodesModel><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>', "2d"),
    ("BT026", '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><Action ID="Fallback"/></TreeNodesModel><BehaviorTree ID="M"><Fallback><AlwaysSuccess/><AlwaysFailure/></Fallback></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><Control ID="Fallback"/></TreeNodesModel><BehaviorTree ID="M"><Fallback><AlwaysSuccess/><AlwaysFailure/></Fallback></BehaviorTree></root>', "Fallback"),
    ("BT300", v4(S + '<SubTree ID="Nope"/>'), '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><SubTree ID="Yes"/></BehaviorTree><BehaviorTree ID="Yes"><AlwaysSuccess/></BehaviorTree></root>', "Nope"),
    ("BT301", '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree><BehaviorTree ID="B"><Sequence><SubTree ID="A"/></Sequence></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="A"><BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree><BehaviorTree ID="B"><Sequence><AlwaysSuccess/></Sequence></BehaviorTree></root>', "A"),
    ("BT302", '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><SubTree ID="S"><AlwaysSuccess/></SubTree></BehaviorTree><BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><SubTree ID="S"/></BehaviorTree><BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree></root>', "SubTree"),
    ("BT303", '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><SubTree ID="S"><input_port name="goal"/></SubTree></TreeNodesModel><BehaviorTree ID="M"><SubTree ID="S"/></BehaviorTree><BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree></root>',
     '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><SubTree ID="S"><input_port name="goal"/></SubTree></TreeNodesModel><BehaviorTree ID="M"><SubTree ID="S" goal="{g}"/></BehaviorTree><BehaviorTree ID="S"><AlwaysSuccess/></BehaviorTree></root>', "SubTree"),
]


@pytest.mark.parametrize("code,bad,good,covered", CASES, ids=[f"{c[0]}-{i}" for i, c in enumerate(CASES)])
def test_rule(code, bad, good, covered, palette):
    doc, diags = check_text(bad, palette)
    hits = [d for d in diags if d.code == code]
    assert hits, f"{code} not reported: {[(d.code, d.message) for d in diags]}"
    d = hits[0]
    assert covered in bad[d.span.start : d.span.end], (bad[d.span.start : d.span.end], covered)
    assert len(d.message) > 30  # says what is wrong and what to do
    _doc, good_diags = check_text(good, palette)
    assert code not in {g.code for g in good_diags}, [(g.code, g.message) for g in good_diags]


def test_good_documents_have_no_errors(palette):
    for _code, _bad, good, _c in CASES:
        _doc, diags = check_text(good, palette)
        assert not [d for d in diags if d.severity == Severity.ERROR], (good, [(d.code, d.message) for d in diags])


def test_did_you_mean_for_nodes_and_ports(palette):
    _doc, diags = check_text(v4(S + '<moveTo x="1" y="2"/>'), palette)
    assert "Did you mean MoveTo?" in diags[0].message
    _doc, diags = check_text(v4(S + '<MoveTo x="1" yy="2"/>'), palette)
    msgs = " ".join(d.message for d in diags)
    assert "Did you mean y?" in msgs


def test_document_tree_nodes_model_extends_the_palette():
    text = '<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><Action ID="Beep"><input_port name="hz" type="int" default="440"/></Action></TreeNodesModel><BehaviorTree ID="M"><Beep hz="x"/></BehaviorTree></root>'
    _doc, diags = check_text(text)
    assert [d.code for d in diags if d.severity == Severity.ERROR] == ["BT102"]


def test_v3_file_is_checked_against_v3_builtins():
    text = '<root main_tree_to_execute="M"><BehaviorTree ID="M"><SequenceStar><RetryUntilSuccesful num_attempts="2"><AlwaysSuccess/></RetryUntilSuccesful></SequenceStar></BehaviorTree></root>'
    _doc, diags = check_text(text)
    assert [d.code for d in diags] == ["BT012"]


def test_nav2_palette_file_loads_with_81_models():
    from treewright.bt.palette import load_palette_file

    models = load_palette_file(NAV2_PALETTE)
    assert len(models) == 81
    assert {"RecoveryNode", "PipelineSequence", "RateController"} <= {m.name for m in models}


def test_file_without_trees_or_models_is_flagged():
    _doc, diags = check_text('<root BTCPP_format="4"></root>')
    assert [d.code for d in diags] == ["BT024"]
    _doc, diags = check_text('<root BTCPP_format="4"><TreeNodesModel><Action ID="A"/></TreeNodesModel></root>')
    assert diags == []  # a palette file is fine on its own


def test_unknown_model_kind_in_tree_nodes_model():
    _doc, diags = check_text('<root BTCPP_format="4"><TreeNodesModel><input_port name="x"/></TreeNodesModel></root>')
    assert [d.code for d in diags] == ["BT025"]


def test_include_turns_unknown_subtree_into_a_warning():
    text = '<root BTCPP_format="4" main_tree_to_execute="M"><include path="other.xml"/><BehaviorTree ID="M"><SubTree ID="FromOther"/></BehaviorTree></root>'
    _doc, diags = check_text(text)
    assert [(d.code, d.severity) for d in diags] == [("BT018", Severity.WARNING), ("BT300", Severity.WARNING)]


def test_ranges_are_exact_for_attribute_values_with_entities(palette):
    text = v4(S + '<Repeat num_cycles="&amp;x"><IsReady/></Repeat>')
    _doc, diags = check_text(text, palette)
    d = next(d for d in diags if d.code == "BT102")
    assert text[d.span.start : d.span.end] == "&amp;x" and 'value "&x"' in d.message


@pytest.mark.parametrize(
    "bad,good",
    [
        ('<Script code="x := "/>', '<Script code="x := 1"/>'),
        ('<Sequence><Script code="x := 1"/><ScriptCondition code="x === 1"/></Sequence>', '<Sequence><Script code="x := 1"/><ScriptCondition code="x == 1"/></Sequence>'),
        ('<IsReady _skipIf="done &amp;&amp;"/>', '<IsReady _skipIf="done &amp;&amp; ready"/>'),
        ('<Precondition if="a ==" else="FAILURE"><IsReady/></Precondition>', '<Precondition if="a == 1" else="FAILURE"><IsReady/></Precondition>'),
    ],
)
def test_scripts_that_do_not_parse(bad, good, palette):
    _doc, diags = check_text(v4(S + bad), palette)
    assert "BT107" in [d.code for d in diags]
    _doc, diags = check_text(v4(S + good), palette)
    assert "BT107" not in [d.code for d in diags]


def test_script_assignments_count_as_writes(palette):
    text = v4(S + '<Sequence><Script code="gx := 2; gy = 3"/><MoveTo x="{gx}" y="{gy}"/></Sequence>')
    _doc, diags = check_text(text, palette)
    assert "BT104" not in [d.code for d in diags]


def test_includes_are_read_relative_to_the_file(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "sub.xml").write_text(
        '<root BTCPP_format="4"><TreeNodesModel><Action ID="Beep"/></TreeNodesModel>'
        '<BehaviorTree ID="Sub"><Beep/></BehaviorTree><include path="deeper.xml"/></root>')
    (tmp_path / "lib" / "deeper.xml").write_text('<root BTCPP_format="4"><BehaviorTree ID="Deep"><AlwaysSuccess/></BehaviorTree></root>')
    main = tmp_path / "main.xml"
    text = ('<root BTCPP_format="4" main_tree_to_execute="M"><include path="lib/sub.xml"/>'
            '<BehaviorTree ID="M"><Sequence><SubTree ID="Sub"/><SubTree ID="Deep"/><Beep/></Sequence></BehaviorTree></root>')
    main.write_text(text)
    _doc, diags = check_text(text, path=str(main))
    assert diags == [], [(d.code, d.message) for d in diags]
    # unsaved text cannot resolve the include: a warning, and unknown SubTrees become warnings
    _doc, diags = check_text(text)
    assert {(d.code, d.severity) for d in diags} >= {("BT018", Severity.WARNING), ("BT300", Severity.WARNING)}
    missing = text.replace("lib/sub.xml", "lib/nope.xml")
    _doc, diags = check_text(missing, path=str(main))
    assert any(d.code == "BT018" and "cannot read" in d.message for d in diags)
    ros = text.replace('path="lib/sub.xml"', 'ros_pkg="my_pkg" path="trees/sub.xml"')
    _doc, diags = check_text(ros, path=str(main))
    assert any(d.code == "BT018" and "ros_pkg" in d.message for d in diags)


def test_a_model_named_like_a_builtin_of_another_category_is_ignored_and_one_of_the_same_refines_it():
    """<Action ID="Fallback"> would turn every Fallback into a leaf: it is refused (BT026) and Fallback keeps
    its rules; a Sleep model (same category) may declare the ports your own Sleep has."""
    text = ('<root BTCPP_format="4" main_tree_to_execute="M"><TreeNodesModel><Action ID="Fallback"/>'
            '<Action ID="Sleep"><input_port name="msec"/><input_port name="x"/></Action></TreeNodesModel>'
            '<BehaviorTree ID="M"><Fallback><Sleep msec="1" x="2"/><AlwaysFailure/></Fallback></BehaviorTree></root>')
    _doc, diags = check_text(text)
    assert [d.code for d in diags] == ["BT026"]
    assert "built-in Control" in diags[0].message and "another name" in diags[0].message
