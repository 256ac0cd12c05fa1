"""The CLI contract other tools depend on: exit codes, JSON keys, fix output."""
import json
import subprocess
import sys

import pytest
from lxml import etree

from core_helpers import NAV2, NAV2_PALETTE

BAD = '<root BTCPP_format="4" main_tree_to_execute="M">\n  <BehaviorTree ID="M">\n    <Sequence>\n      <moveTo x="1" y="2"/>\n    </Sequence>\n  </BehaviorTree>\n</root>\n'
PALETTE = '<root BTCPP_format="4"><TreeNodesModel><Action ID="MoveTo"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action></TreeNodesModel></root>'


def tw(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "treewright.cli", *args], capture_output=True, text=True, input=stdin, timeout=120)


@pytest.fixture
def files(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text(BAD)
    pal = tmp_path / "pal.xml"
    pal.write_text(PALETTE)
    return bad, pal


def test_check_json_contract(files):
    bad, pal = files
    r = tw("check", "--palette", str(pal), "--format", "json", str(bad))
    assert r.returncode == 1
    items = json.loads(r.stdout)
    assert items and set(items[0]) == {"file", "line", "column", "end_line", "end_column", "severity", "code", "message", "fixes"}
    d = items[0]
    assert (d["file"], d["line"], d["column"], d["end_line"], d["end_column"], d["code"]) == (str(bad), 4, 8, 4, 14, "BT030")
    assert d["severity"] == "error" and d["fixes"][0] == "Rename to MoveTo"


def test_check_exit_codes(files, tmp_path):
    bad, pal = files
    good = tmp_path / "good.xml"
    good.write_text(BAD.replace("moveTo", "MoveTo"))
    assert tw("check", "--palette", str(pal), str(good)).returncode == 0
    assert tw("check", "--palette", str(pal), str(good), str(bad)).returncode == 1
    r = tw("check", str(tmp_path / "missing.xml"))
    assert r.returncode == 2 and "cannot read" in r.stderr
    r = tw("check", "--palette", str(tmp_path / "nope.xml"), str(good))
    assert r.returncode == 2 and "palette" in r.stderr
    assert tw("check").returncode == 2  # usage
    r = tw("check", "--format", "text", "-", stdin=BAD)
    assert r.returncode == 1 and "<stdin>" not in r.stdout and "-:4:8: error BT030" in r.stdout


def test_fix_prints_writes_and_outputs(files, tmp_path):
    bad, pal = files
    r = tw("fix", "--palette", str(pal), str(bad))
    assert r.returncode == 0 and r.stdout == BAD.replace("moveTo", "MoveTo")
    assert "fixed BT030: Rename to MoveTo" in r.stderr
    out = tmp_path / "out.xml"
    assert tw("fix", "--palette", str(pal), "-o", str(out), str(bad)).returncode == 0
    assert out.read_text() == BAD.replace("moveTo", "MoveTo") and bad.read_text() == BAD
    assert tw("fix", "--palette", str(pal), "--write", str(bad)).returncode == 0
    assert bad.read_text() == BAD.replace("moveTo", "MoveTo")


def test_fix_reports_each_kind_of_fix_once_with_a_count(files, tmp_path):
    _bad, pal = files
    many = tmp_path / "many.xml"
    many.write_text(BAD.replace('<moveTo x="1" y="2"/>', '<moveTo x="1" y="2"/>' * 3))
    r = tw("fix", "--palette", str(pal), str(many))
    assert r.returncode == 0 and r.stdout.count("<MoveTo ") == 3
    assert r.stderr.splitlines() == ["fixed BT030: Rename to MoveTo (x3)"]


def test_fix_exit_1_when_errors_remain(files):
    bad, _pal = files
    r = tw("fix", str(bad))  # no palette: moveTo is unknown and nothing safe fixes it
    assert r.returncode == 1 and r.stdout == BAD and "left:" in r.stderr


def test_schema_is_a_valid_xsd_that_validates_nav2(tmp_path):
    out = tmp_path / "nav2.xsd"
    r = tw("schema", "--palette", str(NAV2_PALETTE), "-o", str(out))
    assert r.returncode == 0
    schema = etree.XMLSchema(etree.parse(str(out)))
    assert schema.validate(etree.parse(str(NAV2 / "navigate_w_replanning_time.xml")))
    broken = etree.fromstring(b'<root BTCPP_format="4"><BehaviorTree ID="M"><Inverter><AlwaysSuccess/><AlwaysSuccess/></Inverter></BehaviorTree></root>')
    assert not schema.validate(broken)
    unknown_port = etree.fromstring(b'<root BTCPP_format="4"><BehaviorTree ID="M"><Wait wait_duration="1" speed="2"/></BehaviorTree></root>')
    assert not schema.validate(unknown_port)


def test_help_explains_itself():
    r = tw("--help")
    assert r.returncode == 0 and "check" in r.stdout and "fix" in r.stdout
    r = tw("check", "--help")
    assert "Exit 0" in r.stdout and "--palette" in r.stdout


def test_fix_writes_back_the_files_own_bytes_and_encoding(tmp_path, files):
    """An ISO-8859-1 file (declared) keeps its encoding, and a UTF-8 file's invalid bytes survive: only
    the fixed range changes, byte for byte."""
    _bad, pal = files
    latin = tmp_path / "latin.xml"
    before = ('<?xml version="1.0" encoding="ISO-8859-1"?>\n' + BAD.replace("<Sequence>", '<Sequence name="caf\xe9">')).encode("latin-1")
    latin.write_bytes(before)
    r = tw("check", "--palette", str(pal), "--format", "json", str(latin))
    assert [d["code"] for d in json.loads(r.stdout)] == ["BT030"]
    assert tw("fix", "--palette", str(pal), "--write", str(latin)).returncode == 0
    assert latin.read_bytes() == before.replace(b"moveTo", b"MoveTo")
    raw = tmp_path / "raw.xml"
    before = BAD.replace("<Sequence>", "<Sequence><!-- caf\xe9 \xff -->").encode("latin-1")  # not UTF-8
    raw.write_bytes(before)
    r = subprocess.run([sys.executable, "-m", "treewright.cli", "fix", "--palette", str(pal), str(raw)], capture_output=True, timeout=120)
    assert r.returncode == 0 and r.stdout == before.replace(b"moveTo", b"MoveTo")


def test_utf16_files_are_read_reported_and_fixed_to_utf8(tmp_path, files):
    """BehaviorTree.CPP (tinyxml2) reads UTF-8 only: a UTF-16 file is checked all the same, gets BT003 at
    its start, and fix writes it as UTF-8 (its declaration too)."""
    _bad, pal = files
    wide = tmp_path / "wide.xml"
    text = '<?xml version="1.0" encoding="UTF-16"?>\n' + BAD
    wide.write_bytes(text.encode("utf-16"))
    r = tw("check", "--palette", str(pal), "--format", "json", str(wide))
    found = json.loads(r.stdout)
    assert r.returncode == 1 and [(d["code"], d["line"], d["column"]) for d in found] == [("BT003", 1, 1), ("BT030", 5, 8)]
    assert "UTF-8 only" in found[0]["message"]
    out = tmp_path / "out.xml"
    r = tw("fix", "--palette", str(pal), "-o", str(out), str(wide))
    assert r.returncode == 0 and "fixed BT003: Save as UTF-8" in r.stderr
    assert out.read_bytes() == text.replace("UTF-16", "UTF-8").replace("moveTo", "MoveTo").encode("utf-8")


def test_a_palette_model_that_names_a_builtin_of_another_category_is_warned_about(tmp_path, files):
    bad, _pal = files
    pal = tmp_path / "clash.xml"
    pal.write_text('<root BTCPP_format="4"><TreeNodesModel><Action ID="Sequence"/><Action ID="MoveTo"/></TreeNodesModel></root>')
    r = tw("check", "--palette", str(pal), str(bad))
    assert f"warning: palette {pal}: Sequence is a built-in Control" in r.stderr
    assert "BT042" not in r.stdout and "BT030" in r.stdout  # Sequence keeps its rules; moveTo is still unknown
