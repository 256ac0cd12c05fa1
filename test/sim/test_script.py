"""BT.CPP scripting: parser, operators, typing rules; numeric results cross-checked with BT.CPP."""
from __future__ import annotations

import behaviortreepy as bt
import pytest

from treewright.sim.executor import Blackboard
from treewright.bt.script import ScriptError, ScriptSyntaxError, parse_script, validate_script


def run(code: str, **init):
    bb = Blackboard(values=init)
    value = parse_script(code).evaluate(bb)
    return value, bb


@pytest.mark.parametrize(
    "code,expected",
    [
        ("1 + 2 * 3", 7.0),
        ("(1 + 2) * 3", 9.0),
        ("2 + 3 * 4 - -1", 15.0),
        ("7 / 2", 3.5),
        ("10 - 4 - 3", 3.0),  # left associative as in BT.CPP 4.10 (4.8's lexy grammar gave 9)
        ("5 & 3 | 8", 9.0),
        ("6 ^ 3", 5.0),
        ("~5", -6.0),
        ("!0", 1.0),
        ("!3", 0.0),
        ("1 && 0", 0.0),
        ("1 || 0", 1.0),
        ("1 || 0 && 0", 1.0),  # && binds tighter than || in 4.10 (4.8 read it left to right: 0)
        ("4 ^ 1 & 5", 5.0),  # & binds tighter than ^
        ("1 < 2 < 3", 1.0),  # chained comparison
        ("3 > 2 > 2", 0.0),
        ("'a' == 'a'", 1.0),
        ("'3' == 3", 1.0),  # string compared with a number converts the string
        ("0x1F", 31),
        ("1e3", 1000.0),
        ("1 ? 'a' : 'b'", "a"),
        ("0 ? 'a' : 'b'", "b"),
        ("'a' + 'b'", "ab"),
        ("'a' .. 2", "a2"),
        ("'a' .. 2.5", "a2.500000"),
        ("true", 1.0),
        ("false || true", 1.0),
        ("0.1 + 0.2 == 0.3", 1.0),  # doubles compare with float epsilon
    ],
)
def test_expressions(code, expected):
    value, _ = run(code)
    assert value == expected
    assert type(value) is type(expected)


def test_statements_assignment_and_last_value():
    value, bb = run("x := 1; y := x + 1; x += 4; s := 'p' .. y")
    assert bb["x"] == 5 and isinstance(bb["x"], int)  # an int entry stays int
    assert bb["y"] == 2.0
    assert bb["s"] == "p2.000000"
    assert value == "p2.000000"


def test_compound_assignments():
    _, bb = run("a := 10.0; a -= 2; a *= 3; a /= 4; t := 'x'; t += 'y'")
    assert bb["a"] == 6.0
    assert bb["t"] == "xy"


def test_assign_existing_requires_entry():
    with pytest.raises(ScriptError, match=r"doesn't exist, yet"):
        run("x = 1")


def test_unknown_variable():
    with pytest.raises(ScriptError, match="Variable not found: y"):
        run("x := y")


def test_string_to_int_entry_is_converted_and_bad_string_fails():
    _, bb = run("x := 5; x = '7'")
    assert bb["x"] == 7
    with pytest.raises(ScriptError):
        run("x := 5; x = 'abc'")


def test_int_entry_rejects_fraction():
    with pytest.raises(ScriptError, match="integer"):
        run("x := 1; x /= 2")


def test_string_entry_rejects_number():
    with pytest.raises(ScriptError, match="std::string"):
        run("x := 'abc'; x = 5")


def test_mixing_types_in_arithmetic_fails():
    with pytest.raises(ScriptError, match="not permitted"):
        run("'a' - 1")
    with pytest.raises(ScriptError, match="Invalid operator"):
        run("-'a'")


def test_typed_entry_from_port_converts_strings():
    bb = Blackboard()
    e = bb.create_entry("n", "int")
    parse_script("n := '42'").evaluate(bb)
    assert e.value == 42


def test_root_blackboard_with_at():
    root = Blackboard(values={"g": 1})
    child = Blackboard(parent=root)
    parse_script("@g += 2; @h := 'x'").evaluate(child)
    assert root["g"] == 3 and root["h"] == "x"
    assert "h" not in child.entries


def test_update_counter_moves_on_assignment():
    bb = Blackboard()
    parse_script("k := 1").evaluate(bb)
    first = bb.get_entry("k").seq
    parse_script("k = 2").evaluate(bb)
    assert bb.get_entry("k").seq == first + 1


@pytest.mark.parametrize(
    "code,pos",
    [("x := ", 5), ("(1 + 2", 6), ("1 +* 2", 3), ("'open", 0), ("3foo", 0), ("1 ? 2", 5), ("", 0), ("x := 65.", 5)],
)
def test_syntax_errors_have_positions(code, pos):
    with pytest.raises(ScriptSyntaxError) as e:
        parse_script(code)
    assert e.value.pos == pos
    assert validate_script(code) is not None


def test_assignment_target_must_be_a_name():
    with pytest.raises(ScriptSyntaxError, match="blackboard entry"):
        parse_script("1 := 2")


def test_valid_scripts_validate():
    assert validate_script("a := 1; b := a > 0 ? 'yes' : 'no';") is None
    assert validate_script("x:=1 y:=2") is None  # statements need no ';' in BT.CPP 4.10


NUMERIC = [
    "1 + 2 * 3", "7 / 2", "5 & 3 | 8", "~5", "!0", "1 && 0", "1 < 2 < 3", "'3' == 3", "0x1F", "1e3",
    "(2 + 3) * (4 - 1) / 5", "2 > 1 ? 10 : 20", "3 == 3.0",
    "-2 * -3", "!(1 < 2)", "2 - 3 < 0", "1 + 1 == 2 && 'a' == 'a'",
]


@pytest.mark.parametrize("expr", NUMERIC)
def test_numeric_results_match_btcpp(expr):
    f = bt.BehaviorTreeFactory()
    code = ("r := " + expr).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("'", "&apos;")
    tree = f.create_tree_from_text(
        f'<root BTCPP_format="4"><BehaviorTree ID="M"><Script code="{code}"/></BehaviorTree></root>'
    )
    assert tree.tick_exactly_once() == bt.NodeStatus.SUCCESS
    expected = tree.root_blackboard().get_double("r")
    value, _ = run("r := " + expr)
    assert float(value) == pytest.approx(expected)
