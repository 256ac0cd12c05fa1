"""One type table (treewright.bt.types): BT.CPP 4.10's convertFromString case by case, and the validator
and the executor reading it alike (issue 11 item 1), checked against the real BT.CPP where its built-in
ports have the type."""
import math

import behaviortreepy as btpy
import pytest

from treewright.bt import types as T
from treewright.bt.palette import NodeModel, Palette, PortModel
from treewright.check import Severity, check_text
from treewright.sim.executor import convert_from_string

ERR = "error"

# (kind, text, value or ERR, ignored rest): src/basic_types.cpp of BT.CPP 4.10 (std::from_chars)
CASES = [
    ("int32", "2", 2, ""), ("int32", "-7", -7, ""), ("int32", "2.5", 2, ".5"), ("int32", "2abc", 2, "abc"),
    ("int32", "+2", ERR, None), ("int32", " 2", ERR, None), ("int32", "2 ", 2, " "), ("int32", "x", ERR, None),
    ("int32", "", ERR, None), ("int32", "-", ERR, None), ("int32", "0x10", 0, "x10"), ("int32", "infinity", ERR, None),
    ("int32", "2147483647", 2147483647, ""), ("int32", "2147483648", ERR, None), ("int32", "-2147483648", -2147483648, ""),
    ("int8", "127", 127, ""), ("int8", "128", ERR, None), ("int16", "-32769", ERR, None),
    ("int64", "9223372036854775807", 2**63 - 1, ""), ("int64", "9223372036854775808", ERR, None),
    ("uint32", "-1", ERR, None), ("uint8", "255", 255, ""), ("uint8", "256", ERR, None), ("uint16", "1.9", 1, ".9"),
    ("uint64", "-1", ERR, None), ("uint64", "18446744073709551615", 2**64 - 1, ""), ("uint64", "18446744073709551616", ERR, None),
    ("uint64", "+1", ERR, None),
    ("double", "0.5", 0.5, ""), ("double", "-.5", -0.5, ""), ("double", "5.", 5.0, ""), ("double", "1e3", 1000.0, ""),
    ("double", "1e", 1.0, "e"), ("double", "1.5x", 1.5, "x"), ("double", "+1", ERR, None), ("double", " 1", ERR, None),
    ("double", "inf", math.inf, ""), ("double", "-Infinity", -math.inf, ""), ("double", "INF", math.inf, ""),
    ("double", "infinity", math.inf, ""), ("double", "infinit", math.inf, "init"), ("double", "nan", "nan", ""),
    ("double", "NaN(123)", "nan", ""), ("double", "0x1p3", 0.0, "x1p3"), ("double", "x", ERR, None), ("double", "", ERR, None),
    ("double", "1e400", ERR, None), ("float", "1e39", ERR, None), ("float", "3.5", 3.5, ""),
    ("bool", "true", True, ""), ("bool", "True", True, ""), ("bool", "TRUE", True, ""), ("bool", "1", True, ""),
    ("bool", "false", False, ""), ("bool", "False", False, ""), ("bool", "FALSE", False, ""), ("bool", "0", False, ""),
    ("bool", "tRue", ERR, None), ("bool", " true", ERR, None), ("bool", "yes", ERR, None), ("bool", "2", ERR, None),
    ("status", "SUCCESS", "SUCCESS", ""), ("status", "IDLE", "IDLE", ""), ("status", "SKIPPED", "SKIPPED", ""),
    ("status", "success", ERR, None), ("status", " SUCCESS", ERR, None),
    ("stoul", " 2", 2, ""), ("stoul", "+2", 2, ""), ("stoul", "2.5", 2, ".5"), ("stoul", "x", ERR, None),
    ("string", " any text ", " any text ", ""), ("any", "", "", ""),
]


@pytest.mark.parametrize("kind,text,value,rest", CASES)
def test_convert_from_string_as_btcpp_4_10(kind, text, value, rest):
    if value == ERR:
        with pytest.raises(T.ConversionError):
            T.convert(kind, text)
        assert not T.accepts(kind, text)
        return
    c = T.convert(kind, text)
    if value == "nan":
        assert math.isnan(c.value)
    else:
        assert c.value == value and type(c.value) is type(value)
    assert c.rest == rest and c.partial == bool(rest)


def test_messages_are_btcpp_messages():
    with pytest.raises(T.ConversionError, match=r"^Can't convert string \[\+2\] to integer$"):
        T.convert("int32", "+2")
    with pytest.raises(T.ConversionError, match=r"^Value out of bound when converting \[-1\] to integer$"):
        T.convert("uint32", "-1")
    with pytest.raises(T.ConversionError, match=r"^convertFromString\(\): invalid bool conversion$"):
        T.convert("bool", "yes")


VALUES = ["x", "2.5", "+2", " 2", "infinity", "-1", "7", "true", "SUCCESS", "1e3", ""]


def _validator_accepts(type_name: str, value: str) -> bool:
    palette = Palette("4", [NodeModel("Use", "Action", {"p": PortModel("p", "input", type_name)})])
    xml = f'<root BTCPP_format="4"><BehaviorTree ID="M"><Use p="{value}"/></BehaviorTree></root>'
    _doc, diags = check_text(xml, palette)
    return not any(d.severity == Severity.ERROR for d in diags)


def _executor_accepts(type_name: str, value: str) -> bool:
    try:
        convert_from_string(value, type_name)
    except ValueError:
        return False
    return True


@pytest.mark.parametrize("type_name", sorted(T.TYPE_KINDS))
def test_validator_and_executor_agree_on_every_type_name(type_name):
    k = T.kind(type_name)
    for value in VALUES:
        table = T.accepts(k, value)
        assert _validator_accepts(type_name, value) == table, (type_name, value)
        assert _executor_accepts(type_name, value) == table, (type_name, value)


def test_partial_read_is_a_warning_with_the_fix():
    palette = Palette("4", [NodeModel("Use", "Action", {"p": PortModel("p", "input", "int")})])
    _doc, diags = check_text('<root BTCPP_format="4"><BehaviorTree ID="M"><Use p="2.5"/></BehaviorTree></root>', palette)
    d = next(d for d in diags if d.code == "BT102")
    assert d.severity == Severity.WARNING and "reads '2.5' as 2" in d.message and d.fixes[0].title == "Write 2"
    assert convert_from_string("2.5", "int") == 2  # the executor reads it as BT.CPP does


def _btcpp_accepts(xml_body: str, tick: bool) -> bool:
    f = btpy.BehaviorTreeFactory()
    f.register_simple_action("Ok", lambda node: btpy.NodeStatus.SUCCESS)
    try:
        tree = f.create_tree_from_text(f'<root BTCPP_format="4"><BehaviorTree ID="M">{xml_body}</BehaviorTree></root>')
        if tick:
            tree.tick_once()  # NodeStatus is an enum: BT.CPP converts it when the node reads it, not at load
    except Exception:
        return False
    return True


# built-in ports of each kind: (node, port, its type in the built-in table, body around the value)
BUILTIN_PORTS = [
    ("Repeat", "num_cycles", '<Repeat num_cycles="{}"><Ok/></Repeat>'),
    ("Timeout", "msec", '<Timeout msec="{}"><Ok/></Timeout>'),
    ("RunOnce", "then_skip", '<RunOnce then_skip="{}"><Ok/></RunOnce>'),
    ("Precondition", "else", '<Precondition if="false" else="{}"><Ok/></Precondition>'),
]


@pytest.mark.parametrize("node,port,body", BUILTIN_PORTS)
def test_table_agrees_with_real_btcpp_on_builtin_ports(node, port, body):
    """BT.CPP (behaviortreepy, 4.8) converts each literal at load exactly as the table says."""
    type_name = Palette("4").get(node).ports[port].type
    for value in VALUES:
        xml = body.replace("{}", value)
        ours = _validator_accepts_body(xml)
        assert ours == _btcpp_accepts(xml, tick=node == "Precondition") == T.accepts(T.kind(type_name), value), (node, value)


def _validator_accepts_body(body: str) -> bool:
    palette = Palette("4", [NodeModel("Ok", "Action")])
    _doc, diags = check_text(f'<root BTCPP_format="4"><BehaviorTree ID="M">{body}</BehaviorTree></root>', palette)
    return not any(d.severity == Severity.ERROR for d in diags)


# -- composite types: BT.CPP 4.10's std::vector<T> (basic_types.cpp) and Nav2's messages
# (navigation2 nav2_behavior_tree/include/nav2_behavior_tree/bt_utils.hpp): splitString(text, ';'), then
# one convertFromString per field; Nav2 throws "invalid number of fields for point attribute)" and BT.CPP
# wraps it: 'The port with name "test" and value "..." can not be converted to geometry_msgs::msg::Point'
_POSE = "0;map;1.0;2.0;3.0;4.0;5.0;6.0;7.0"
COMPOSITE_CASES = [
    ("geometry_msgs::msg::Point", "1.0;2.0;3.0", True), ("geometry_msgs::msg::Point", "1.0;2.0;3.0;4.0", False),
    ("geometry_msgs::msg::Point", "1.0;2.0", False), ("geometry_msgs::msg::Point", "1.0;x;3.0", False),
    ("geometry_msgs::msg::Point", "1.0;2.0;3.0;", True),  # splitString: no field after a last ';'
    ("geometry_msgs::msg::Point", "1.0;;3.0", False), ("geometry_msgs::msg::Point", "", False),
    ("geometry_msgs::msg::Point", 'json:{"x": 1}', True),  # Nav2's convertFromJSON: not judged
    ("geometry_msgs::msg::Quaternion", "0.7;0.0;0.0;0.7", True), ("geometry_msgs::msg::Quaternion", "1.0;2.0;3.0", False),
    ("geometry_msgs::msg::Quaternion", "1.0;2.0;3.0;4.0;5.0", False),
    ("geometry_msgs::msg::PoseStamped", _POSE, True), ("geometry_msgs::msg::PoseStamped", _POSE + ";8.0", False),
    ("geometry_msgs::msg::PoseStamped", "0;map;1.0;2.0;3.0;4.0;5.0;6.0", False),
    ("geometry_msgs::msg::PoseStamped", "x;map;1.0;2.0;3.0;4.0;5.0;6.0;7.0", False),  # sec is an int64
    ("std::vector<geometry_msgs::msg::PoseStamped>", f"{_POSE};0;odom;8.0;9.0;10.0;11.0;12.0;13.0;14.0", True),
    ("vector<geometry_msgs::msg::PoseStamped>", f"{_POSE};{_POSE[:-4]}", False), ("std::vector<geometry_msgs::msg::PoseStamped>", "", True),
    ("nav_msgs::msg::Goals", f"0;map;{_POSE};{_POSE}", True), ("nav_msgs::msg::Goals", f"0;map;{_POSE};{_POSE};8.0", False),
    ("nav_msgs::msg::Goals", "0;map", True), ("nav_msgs::msg::Goals", "0", False),  # (size - 2) % 9 with size_t
    ("nav_msgs::msg::Path", f"0;map;{_POSE}", True), ("nav_msgs::msg::Path", "0;map;0;map;1.0;2.0;3.0;4.0;5.0;6.0;", False),
    ("nav2_msgs::msg::WaypointStatus", f"0;1;{_POSE};8;error", True),
    ("nav2_msgs::msg::WaypointStatus", f"0;1;{_POSE};msg;8.0", False),  # error_code is a uint16
    ("nav2_msgs::msg::WaypointStatus", f"0;1;{_POSE};", False), ("nav2_msgs::msg::WaypointStatus", f"256;1;{_POSE};8;e", False),
    ("vector<nav2_msgs::msg::WaypointStatus>", f"0;1;{_POSE};8;error;9;10;{_POSE};18;msg", True),
    ("vector<nav2_msgs::msg::WaypointStatus>", f"0;1;{_POSE};0;1;{_POSE};", False),
    ("std::set<int>", "100;204;212", True), ("std::set<int>", "100;x", False),
    ("std::vector<int>", "1;2;3", True), ("vector<int>", "1;+2", False), ("std::vector<int>", "", True),
    ("std::vector<int>", "json:[1, 2]", True), ("std::vector<int>", "json:[1, \"a\"]", False), ("std::vector<int>", "json:[1,", False),
    ("std::vector<double>", "0.5;inf", True), ("std::vector<double>", "0.5;a", False),
    ("std::vector<bool>", "true;0", True), ("std::vector<bool>", "true;yes", False),
    ("std::vector<std::string>", "a;;b", True), ("vector<string>", "json:[\"a\", 1]", False),
    # demangled spellings are the same types
    ("std::vector<geometry_msgs::msg::PoseStamped_<std::allocator<void> >, std::allocator<geometry_msgs::msg::PoseStamped_"
     "<std::allocator<void> > > >", _POSE[:-4], False),
    ("std::set<int, std::less<int>, std::allocator<int> >", "1;x", False),
]


@pytest.mark.parametrize("type_name,text,ok", COMPOSITE_CASES)
def test_composite_types_convert_as_btcpp_and_nav2(type_name, text, ok):
    k = T.kind(type_name)
    assert k in T.COMPOSITES, type_name
    assert T.accepts(k, text) == ok
    assert _validator_accepts(type_name, text.replace('"', "&quot;")) == ok
    assert _executor_accepts(type_name, text) == ok


def test_composite_messages_say_the_format():
    palette = Palette("4", [NodeModel("PointPort", "Action", {"test": PortModel("test", "input", "geometry_msgs::msg::Point")}),
                            NodeModel("Status", "Action", {"s": PortModel("s", "input", "nav2_msgs::msg::WaypointStatus")})])
    xml = ('<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence><PointPort test="1.0;2.0;3.0;4.0"/>'
           f'<Status s="0;1;{_POSE};msg;8.0"/></Sequence></BehaviorTree></root>')
    _doc, diags = check_text(xml, palette)
    point, status = [d for d in diags if d.code == "BT102"]
    assert point.severity == Severity.ERROR
    assert point.message.startswith('The port with name "test" and value "1.0;2.0;3.0;4.0" can not be converted to '
                                    "geometry_msgs::msg::Point (invalid number of fields for point attribute: 4 given, exactly 3 expected)")
    assert "x;y;z" in point.message
    assert "field 12 of 13: Can't convert string [msg] to integer" in status.message
    assert "status;index;sec;frame;x;y;z;qx;qy;qz;qw;error_code;error_msg" in status.message
    assert convert_from_string("1;2", "std::vector<int>") == __import__("collections").deque([1, 2])


# -- std::shared_ptr<T>: BT.CPP 4.10 has no convertFromString for it but the generic one (basic_types.h),
# which throws LogicError("You didn't implement the template specialization of convertFromString for this
# type: ..."), and createTree wraps it: 'The port with name "input" and value "" can not be converted to
# std::shared_ptr<TestStruct>' (gtest_ports PortTest.DefaultWronglyOverriden); SharedQueue<T> has one
@pytest.mark.parametrize("type_name,text,ok", [
    ("std::shared_ptr<TestStruct>", "", False), ("std::shared_ptr<TestStruct>", "abc", False),
    ("std::shared_ptr<Point2D>", "json:{\"x\": 1}", True), ("shared_ptr<Point2D>", "1;2", False),
    ("std::shared_ptr<std::deque<int>>", "1;2;3", True), ("std::shared_ptr<std::deque<std::string> >", "a;b", True),
])
def test_shared_ptr_literals(type_name, text, ok):
    assert T.accepts(T.kind(type_name), text) == ok
    assert _validator_accepts(type_name, text.replace('"', "&quot;")) == ok
    assert _executor_accepts(type_name, text) == ok


def test_shared_ptr_literal_is_an_error_with_fixes():
    palette = Palette("4", [NodeModel("NodeWithDefaultNullptr", "Action",
                                      {"input": PortModel("input", "input", "std::shared_ptr<TestStruct>", default="nullptr")})])
    xml = '<root BTCPP_format="4"><BehaviorTree ID="M"><NodeWithDefaultNullptr input=""/></BehaviorTree></root>'
    _doc, diags = check_text(xml, palette)
    d = next(d for d in diags if d.code == "BT102")
    assert d.severity == Severity.ERROR
    assert d.message.startswith('The port with name "input" and value "" can not be converted to std::shared_ptr<TestStruct> '
                                "(You didn't implement the template specialization of convertFromString for this type)")
    assert [f.title for f in d.fixes] == ["Remove input (use the port's default)", "Write {input}"] and d.fixes[0].safe
    ok = '<root BTCPP_format="4"><BehaviorTree ID="M"><NodeWithDefaultNullptr input="{obj}"/></BehaviorTree></root>'
    assert not [d for d in check_text(ok, palette)[1] if d.severity == Severity.ERROR]


def test_shared_ptr_entries_keep_the_polymorphic_warning():
    """BT.CPP 4.9+ connects std::shared_ptr<Cat> to std::shared_ptr<Animal> when the program registers the
    cast (registerPolymorphicCast), so a pointer is an application type there: BT105 stays a warning."""
    palette = Palette("4", [NodeModel("MakeCat", "Action", {"out": PortModel("out", "output", "std::shared_ptr<Cat>")}),
                            NodeModel("UseAnimal", "Action", {"in": PortModel("in", "input", "std::shared_ptr<Animal>")})])
    xml = ('<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence><MakeCat out="{pet}"/><UseAnimal in="{pet}"/>'
           '</Sequence></BehaviorTree></root>')
    d = next(d for d in check_text(xml, palette)[1] if d.code == "BT105")
    assert d.severity == Severity.WARNING and "registerPolymorphicCast" in d.message
