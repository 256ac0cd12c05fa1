"""Grounded decoding: literal values extracted from the description and palette, and the
grammar that admits only them (free-text and non-scalar ports stay free)."""
import json

import pytest

from treewright import ROOT
from treewright.bt.palette import Palette, models_from_tree_nodes_model
from treewright.bt.parse import parse_xml
from treewright.gen.grammar import GrammarOptions, build_grammar
from treewright.gen.grounding import Grounding, as_milliseconds, ground, is_free_text, numbers_in, quoted_in, spans_in

xgr = pytest.importorskip("xgrammar")
from xgrammar.testing import _is_grammar_accept_string  # noqa: E402

PALETTE = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="MoveTo"><input_port name="location" type="std::string" required="true">one of "Parking", "Station A", "Station B"</input_port></Action>
  <Action ID="GoTo"><input_port name="x" type="double" required="true">goal x in metres, at most 12.5</input_port>
    <input_port name="y" type="double" required="true"/></Action>
  <Action ID="Press"><input_port name="button" required="true"/></Action>
  <Action ID="Wave"><input_port name="times" type="int" default="4"/></Action>
  <Action ID="Say"><input_port name="message" type="std::string" required="true"/></Action>
  <Action ID="Show"><input_port name="what" type="std::string" required="true">the sentence to display</input_port></Action>
  <Action ID="Place"><input_port name="pose" type="Pose" required="true"/></Action>
  <Action ID="Detect"><output_port name="found" type="std::string"/></Action>
  <Condition ID="IsClear"/>
</TreeNodesModel></root>"""
DESC = ('Move to "Station A", press \'Button R\' twice, then go to (2, 3) and to x=-1.5; '
        "finally go to the kitchen and wave three times. Wait 2 seconds.")
OPTS = GrammarOptions(max_depth=3, max_children=5, max_ws=2)


def _palette() -> Palette:
    root = parse_xml(PALETTE).root
    return Palette("4", models_from_tree_nodes_model(root[0], "test"))


def _doc(body: str) -> str:
    return (f'<root BTCPP_format="4" main_tree_to_execute="MainTree"><BehaviorTree ID="MainTree">{body}'
            "</BehaviorTree></root>")


@pytest.fixture(scope="module")
def grammar():
    pal = _palette()
    return xgr.Grammar.from_ebnf(build_grammar(pal, OPTS, ground(DESC, pal)))


def accepts(g, body: str) -> bool:
    return _is_grammar_accept_string(g, _doc(body))


# --- extraction ------------------------------------------------------------------------------------

def test_numbers_as_written_and_number_words():
    assert numbers_in("go to (2, 3), then -3 and 2.5; twice, Three times, t9 and x-1") == \
        ["2", "3", "-3", "2.5", "2", "3", "1"]
    g = ground(DESC, _palette())
    # twice, (2, 3), -1.5, three, 2 seconds; then 12.5 from a port doc and 4 a port default; deduplicated
    assert g.numbers == ["2", "3", "-1.5", "12.5", "4"]
    assert "1" not in g.numbers  # the doc's "one of" is no value


def test_strings_quotes_palette_docs_and_spans():
    g = ground(DESC, _palette())
    s = g.strings
    assert s[:2] == ["Station A", "Button R"]  # quoted strings of the description first, in order
    assert {"Parking", "Station B"} <= set(s)  # quoted in a port doc
    assert {"kitchen", "the kitchen", "go to the kitchen", "Move", "move", "Move to"} <= set(s)
    assert "to the kitchen and" in s and "finally go to the kitchen" not in s  # at most 4 words
    assert "Station E" not in s and "kitchen and wave three" in s
    assert "3 and to" not in s  # spans do not cross punctuation
    assert len(s) == len(set(s))
    assert quoted_in("put it on the robot's tray and the user's cup") == []
    assert quoted_in("press 'Button R' or \u201cStop\u201d") == ["Button R", "Stop"]


def test_a_decimal_is_one_word_of_a_span():
    # the model wrote <Pour liquid="0" .../> for "pour 0.04 liters of rum": "0" was a span, cut from 0.04
    s = spans_in("pour 0.04 liters of rum, serve at seat 6. Then v1.2 here")
    assert "0.04" in s and "pour 0.04 liters" in s and "0" not in s and "04" not in s
    assert "6" in s and "seat 6" in s and "6 Then" not in s  # a full stop still ends the run
    assert "v1.2" in s and "v1" not in s


def test_span_cap_keeps_short_spans_first():
    text = " ".join(f"w{i}" for i in range(100))
    assert spans_in(text)[:3] == ["w0", "w1", "w2"]
    g = ground(text, max_spans=120)
    assert len(g.strings) == 120 and "w99" in g.strings and not any(len(x.split()) > 2 for x in g.strings)


def test_free_text_ports_and_milliseconds():
    pal = _palette()
    assert is_free_text(pal.nodes["Say"].ports["message"]) and is_free_text(pal.nodes["Show"].ports["what"])
    assert not is_free_text(pal.nodes["MoveTo"].ports["location"])
    assert as_milliseconds(["2", "2.5", "-1", "0.0001"]) == ["2000", "2500", "2"]


# --- the grounded grammar --------------------------------------------------------------------------

def test_grounded_values_accepted_invented_rejected(grammar):
    assert accepts(grammar, '<Sequence><MoveTo location="Station A"/><GoTo x="2" y="-1.5"/>'
                            '<Press button="Button R"/><MoveTo location="kitchen"/><Wave times="3"/></Sequence>')
    assert accepts(grammar, '<MoveTo location="Parking"/>')  # from the port doc
    assert not accepts(grammar, '<MoveTo location="Station E"/>')
    assert not accepts(grammar, '<GoTo x="99" y="3"/>')
    assert accepts(grammar, '<GoTo x="12.5" y="3"/>')
    assert not accepts(grammar, '<Wave times="-1.5"/>')  # grounded, but not an int
    assert not accepts(grammar, '<Press button="Button Q"/>')  # untyped ports are grounded too


def test_blackboard_keys_and_outputs_still_accepted(grammar):
    assert accepts(grammar, '<Sequence><MoveTo location="{goal}"/><GoTo x="{gx}" y="3"/><Detect found="{f}"/></Sequence>')


def test_free_text_and_custom_types_stay_free(grammar):
    assert accepts(grammar, '<Say message="Hello there, world"/>')
    assert accepts(grammar, '<Show what="Anything at all"/>')
    assert accepts(grammar, '<Place pose="1;2;3"/>')


def test_builtin_counts_and_milliseconds(grammar):
    body = '<RetryUntilSuccessful num_attempts="{n}"><IsClear/></RetryUntilSuccessful>'
    assert accepts(grammar, body.replace("{n}", "3"))
    assert accepts(grammar, body.replace("{n}", "-1"))
    assert accepts(grammar, body.replace("{n}", "{tries}"))
    assert not accepts(grammar, body.replace("{n}", "7"))
    assert not accepts(grammar, body.replace("{n}", "-1.5"))
    assert accepts(grammar, '<Repeat num_cycles="2"><IsClear/></Repeat>')
    assert accepts(grammar, '<Timeout msec="2000"><IsClear/></Timeout>')
    assert accepts(grammar, '<Timeout msec="3"><IsClear/></Timeout>')
    assert not accepts(grammar, '<Timeout msec="5000"><IsClear/></Timeout>')
    assert accepts(grammar, '<Delay delay_msec="3000"><IsClear/></Delay>')
    assert accepts(grammar, '<Parallel success_count="7"><IsClear/></Parallel>')  # other built-ins: free


def test_no_grounded_number_falls_back_to_the_free_rule():
    pal = _palette()
    g = xgr.Grammar.from_ebnf(build_grammar(pal, OPTS, Grounding(numbers=[], strings=["Parking"])))
    assert _is_grammar_accept_string(g, _doc('<GoTo x="99" y="0.5"/>'))
    assert _is_grammar_accept_string(g, _doc('<RetryUntilSuccessful num_attempts="7"><IsClear/></RetryUntilSuccessful>'))
    assert not _is_grammar_accept_string(g, _doc('<MoveTo location="Station E"/>'))


def test_markup_in_values_is_xml_escaped():
    pal = _palette()
    g = xgr.Grammar.from_ebnf(build_grammar(pal, OPTS, ground('go to "R&D <lab>" and "Café"', pal)))
    assert _is_grammar_accept_string(g, _doc('<MoveTo location="R&amp;D &lt;lab&gt;"/>'))
    assert not _is_grammar_accept_string(g, _doc('<MoveTo location="R&D <lab>"/>'))
    assert _is_grammar_accept_string(g, _doc('<MoveTo location="Café"/>'))


def test_without_grounding_the_grammar_is_unchanged():
    pal = _palette()
    g = ground(DESC, pal)
    free = build_grammar(pal, OPTS)
    assert build_grammar(pal, GrammarOptions(max_depth=3, max_children=5, max_ws=2, grounded=False), g) == free
    assert "gstr" not in free and "gstr ::=" in build_grammar(pal, OPTS, g)
    assert _is_grammar_accept_string(xgr.Grammar.from_ebnf(free), _doc('<MoveTo location="Station E"/>'))


def test_t9_grounded_grammar_compiles_with_a_tokenizer(tiny_model_dir):
    from transformers import AutoTokenizer

    task = json.loads((ROOT / "tasks" / "t9-multi-station-assembly" / "task.json").read_text())
    pal = Palette.from_files([ROOT / "tasks" / "t9-multi-station-assembly" / "palette.xml"])
    g = ground(task["zero_shot_task"], pal)
    assert {"Station A", "Station D", "Component B", "Finished product", "Parking", "tray"} <= set(g.strings)
    ebnf = build_grammar(pal, None, g)
    tok = AutoTokenizer.from_pretrained(tiny_model_dir)
    info = xgr.TokenizerInfo.from_huggingface(tok, vocab_size=len(tok), stop_token_ids=[tok.eos_token_id])
    assert xgr.GrammarCompiler(info).compile_grammar(ebnf) is not None
    gr = xgr.Grammar.from_ebnf(ebnf)
    ok = '<Sequence><MoveTo location="Station A"/><Pick from="station" item="Component A"/></Sequence>'
    assert _is_grammar_accept_string(gr, _doc(ok))
    assert not _is_grammar_accept_string(gr, _doc('<MoveTo location="Station E"/>'))


def test_one_as_a_pronoun_is_no_number():
    assert numbers_in("grab the next one, then another one; pick one of the bins, one by one") == []
    assert numbers_in("take one photo at each of the 3 stops") == ["1", "3"]


def test_a_point_is_written_whole_or_not_at_all():
    """x/y and lat/lon pairs of optional ports: both or neither (a small model otherwise writes
    <FlyTo lon="45.46"/>), together at the first one's place; a third coordinate and the other ports stay
    optional on their own."""
    root = parse_xml('<root BTCPP_format="4"><TreeNodesModel>'
                     '<Action ID="FlyTo"><input_port name="lat" type="double"/><input_port name="speed" type="double"/>'
                     '<input_port name="lon" type="double"/><input_port name="alt" type="double"/></Action>'
                     '<Action ID="Go"><input_port name="x" type="double"/><input_port name="y" type="double" default="0"/>'
                     '</Action></TreeNodesModel></root>').root
    pal = Palette("4", models_from_tree_nodes_model(root[0], "test"))
    g = xgr.Grammar.from_ebnf(build_grammar(pal, OPTS, ground("Fly to (45.46, 9.19) at 3 m/s, 12 m up; go to 2.", pal)))
    assert accepts(g, '<FlyTo lat="45.46" lon="9.19"/>') and accepts(g, '<FlyTo lat="45.46" lon="9.19" speed="3" alt="12"/>')
    assert accepts(g, "<FlyTo/>") and accepts(g, '<FlyTo speed="3"/>')
    assert not accepts(g, '<FlyTo lon="45.46"/>') and not accepts(g, '<FlyTo lat="45.46"/>')
    assert not accepts(g, '<FlyTo lat="45.46" speed="3"/>')
    # y has a default: x alone is a whole point
    assert accepts(g, '<Go x="2"/>')


def test_a_steps_number_and_once_as_a_conjunction_are_no_values():
    text = "1) rinse at 80 bar; 2) foam; (3) dry 3.5 s. Once inside, go to (1.5, 2) and (3, 1), one after another"
    assert numbers_in(text) == ["80", "3.5", "1.5", "2", "3", "1"]  # the points' numbers stay, "1)" "2)" "(3)" go
    assert numbers_in("Do it once.") == ["1"] and numbers_in("Repeat once more.") == ["1"]


def test_a_reference_to_steps_by_number_and_one_at_a_time_are_no_values():
    text = "(1) go to row 3; (2) scrub; (3) repeat (1)-(2) for row 4; drop bikes one at a time; redo steps 2 to 4"
    assert numbers_in(text) == ["3", "4"]
    assert numbers_in("repeat 5 times") == ["5"] and numbers_in("pick one item") == ["1"]


def test_a_codes_digits_are_no_number_of_their_own():
    assert numbers_in("lower into manhole MH-22, cart LC-07, then 3 m") == ["3"]
