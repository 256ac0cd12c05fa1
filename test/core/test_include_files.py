"""Issue 15, part 2 in the core: included and palette files are read only when regular, within the size
limit, once per file version; the palette globs and settings of the language server are bounded."""
from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from treewright import ide
from treewright.bt.document import is_bt_document
from treewright.bt.files import FILES, read_regular
from treewright.bt.palette import PaletteError, load_palette_file
from treewright.check import check_text
from treewright.lsp.settings import check_settings, expand_palette_globs

from core_helpers import fifo

MAIN = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="{inc}"/>
  <BehaviorTree ID="Main"><SubTree ID="Sub"/></BehaviorTree>
</root>
"""
SUB = '<root BTCPP_format="4"><BehaviorTree ID="{id}"><AlwaysSuccess/></BehaviorTree></root>\n'




def codes(diags) -> list[str]:
    return [d.code for d in diags]


def test_read_regular_refuses_fifo_directory_device_and_oversize(tmp_path):
    with fifo(tmp_path / "p.xml") as p:
        t0 = time.monotonic()
        with pytest.raises(OSError, match="FIFO"):
            read_regular(str(p))
        assert time.monotonic() - t0 < 1
    with pytest.raises(OSError, match="directory"):
        read_regular(str(tmp_path))
    with pytest.raises(OSError, match="character device"):
        read_regular("/dev/zero")
    big = tmp_path / "big.xml"
    big.write_bytes(b" " * 2000)
    with pytest.raises(OSError, match="more than"):
        read_regular(str(big), limit=1000)
    assert read_regular(str(big), limit=2000) == b" " * 2000


def test_fifo_include_is_bt018_without_waiting(tmp_path):
    with fifo(tmp_path / "pipe.xml"):
        main = tmp_path / "main.xml"
        t0 = time.monotonic()
        _, diags = check_text(MAIN.format(inc="pipe.xml"), path=str(main))
        assert time.monotonic() - t0 < 5
        msg = next(d.message for d in diags if d.code == "BT018")
        assert "pipe.xml" in msg and "FIFO" in msg


def test_cli_with_fifo_include_and_fifo_palette_ends(tmp_path):
    with fifo(tmp_path / "pipe.xml"):
        main = tmp_path / "main.xml"
        main.write_text(MAIN.format(inc="pipe.xml"))
        cmd = [sys.executable, "-m", "treewright", "check"]
        r = subprocess.run(cmd + [str(main)], capture_output=True, text=True, timeout=30)
        assert "BT018" in r.stdout and "FIFO" in r.stdout
        r = subprocess.run(cmd + ["--palette", str(tmp_path / "pipe.xml"), str(main)], capture_output=True, text=True,
                           timeout=30)
        assert r.returncode == 2 and "FIFO" in r.stderr


def test_included_files_are_read_once_per_version(tmp_path):
    inc = tmp_path / "sub.xml"
    inc.write_text(SUB.format(id="Sub"))
    main = tmp_path / "main.xml"
    text = MAIN.format(inc="sub.xml")
    before = FILES.reads
    for _ in range(5):
        _, diags = check_text(text, path=str(main))
        assert "BT300" not in codes(diags) and "BT018" not in codes(diags)
    assert FILES.reads - before == 1
    inc.write_text(SUB.format(id="Other"))  # a new version (size and mtime change): read again
    os.utime(inc, ns=(time.time_ns(), time.time_ns() + 10 ** 9))
    _, diags = check_text(text, path=str(main))
    assert FILES.reads - before == 2
    assert any("Sub" in d.message for d in diags if d.severity.name == "ERROR"), diags


def test_palette_files_are_cached_and_never_waited_on(tmp_path):
    pal = tmp_path / "pal.xml"
    pal.write_text('<root><TreeNodesModel><Action ID="FlyTo"/></TreeNodesModel></root>')
    before = FILES.reads
    for _ in range(3):
        assert [m.name for m in load_palette_file(pal)] == ["FlyTo"]
    assert FILES.reads - before == 1
    with fifo(tmp_path / "pp.xml") as p, pytest.raises(PaletteError, match="FIFO"):
        load_palette_file(p)
    with pytest.raises(PaletteError, match="directory"):
        load_palette_file(tmp_path)


def test_bt018_quotes_no_text_of_the_included_file(tmp_path):
    (tmp_path / "secret.xml").write_text('<root>\n<SecretTagXyz password="hunter2">\n</root>\n')
    _, diags = check_text(MAIN.format(inc="secret.xml"), path=str(tmp_path / "main.xml"))
    msg = next(d.message for d in diags if d.code == "BT018")
    assert "secret.xml" in msg and "line 3" in msg
    assert "SecretTagXyz" not in msg and "hunter2" not in msg


def test_palette_glob_expansion_is_bounded(tmp_path):
    for k in range(20):
        (tmp_path / "p" / f"d{k % 3}").mkdir(parents=True, exist_ok=True)
        (tmp_path / "p" / f"d{k % 3}" / f"f{k:02}.xml").write_text("<root/>")
    files, notes = expand_palette_globs(["p/**/*.xml"], str(tmp_path))
    assert len(files) == 20 and not notes
    import glob

    assert sorted(files) == sorted(glob.glob(str(tmp_path / "p/**/*.xml"), recursive=True))
    files, notes = expand_palette_globs(["p/**/*.xml"], str(tmp_path), max_files=5)
    assert len(files) == 5 and "more than 5 files" in notes[0]
    # the time budget: an exhausted budget stops the walk with a note, whatever the machine's speed
    files, notes = expand_palette_globs(["p/**/*.xml"], str(tmp_path), max_files=10**6, seconds=0)
    assert files == [] and len(notes) == 1 and "took longer than 0 s" in notes[0]
    os.symlink(tmp_path / "p", tmp_path / "p" / "d0" / "loop")  # a link loop ends
    files, notes = expand_palette_globs(["p/**/*.xml"], str(tmp_path))
    assert len({os.path.realpath(f) for f in files}) == 20
    assert expand_palette_globs(["missing.xml"], str(tmp_path))[0] == [str(tmp_path / "missing.xml")]


def test_settings_of_the_wrong_type_are_dropped_and_named():
    settings, problems = check_settings({"palettes": 5, "tasks": "t", "generateTimeout": "soon",
                                         "simulationSeeds": [1, "2"], "model": "embedded"})
    assert "palettes" not in settings and settings["tasks"] == ["t"] and settings["model"] == "embedded"
    assert "generateTimeout" not in settings and "simulationSeeds" not in settings
    assert any("treewright.palettes" in p and "a number" in p for p in problems)
    assert len(problems) == 3
    assert check_settings(5) == ({}, ["The treewright settings must be an object, not a number: they are ignored."])


@pytest.mark.parametrize("text,ours", [
    ('<root><BehaviorTree ID="a"/></root>', True),
    ('\ufeff<root><BehaviorTree ID="a"/></root>', True),
    ('<?xml version="1.0"?>\n<!-- c -->\n<Root><BehaviorTree ID="a"/></Root>', True),
    ('<!DOCTYPE root [<!ENTITY x "a>b">]>\n<root><BehaviorTree ID="a"/></root>', True),
    ('<project><BehaviorTree/></project>', False),
    ('<rootless><BehaviorTree/></rootless>', False),
    ("<root/>", False),
    ("<!DOCTYPE", False),
])
def test_which_files_the_editor_serves(text, ours):
    assert is_bt_document(text) is ours


def test_outline_and_graph_are_bounded_and_survive_deep_nesting():
    deep = '<root BTCPP_format="4"><BehaviorTree ID="M">' + "<Sequence>" * 3000
    snap = ide.Snapshot(deep)
    syms = ide.symbols(snap)  # no RecursionError
    assert syms[-1].name.startswith("(outline cut")
    g = ide.tree_graph(snap)
    assert g["truncated"] is True
    wide = '<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence>' + "<AlwaysSuccess/>" * 30000 + \
        "</Sequence></BehaviorTree></root>"
    snap = ide.Snapshot(wide)
    assert len(ide.symbols(snap)[0].children[0].children) < 10001
    g = ide.tree_graph(snap)
    assert g["truncated"] is True and len(g["trees"][0]["children"][0]["children"]) < 10001
