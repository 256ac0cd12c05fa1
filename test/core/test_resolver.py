"""One task and palette resolver: treewright.taskdir finds a task and reads its task.json, and
treewright.bt.palette.resolve loads palettes and returns their warnings; every front end goes through them."""
import json
import re
from pathlib import Path

import pytest

from core_helpers import REPO
from treewright import taskdir
from treewright.bt.palette import Palette, PaletteError, resolve

SERVER = REPO / "server" / "treewright"
#: modules another part of the project owns that still read task.json themselves (move them to
#: taskdir.read_task_json / task_spec when that part is next changed)
TASK_JSON_READERS_ELSEWHERE = {"gen/dataengine.py"}

CONFLICT = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="Fallback"/>
  <Action ID="GoTo"><input_port name="goal"/><foo/></Action>
</TreeNodesModel></root>"""


def test_resolve_gives_the_palette_and_its_warnings(tmp_path):
    f = tmp_path / "p.xml"
    f.write_text(CONFLICT)
    pal, warnings = resolve([f])
    assert "GoTo" in pal.user and pal.get("Fallback").builtin
    assert len(warnings) == 2 and all(w.startswith("palette ") for w in warnings)
    assert "Fallback is a built-in Control" in warnings[0] and "holds <foo>" in warnings[1]
    assert not hasattr(pal, "errors")  # warnings are returned, never attached
    assert Palette.from_files([f]).names() == pal.names()


def test_resolve_strict_raises_and_tolerant_notes(tmp_path):
    good, missing = tmp_path / "p.xml", tmp_path / "missing.xml"
    good.write_text(CONFLICT)
    with pytest.raises(PaletteError):
        resolve([missing, good])
    pal, warnings = resolve([missing, good], strict=False)
    assert "GoTo" in pal.user
    assert warnings[0].startswith("palette not loaded: cannot read palette ") and len(warnings) == 3


def test_task_spec_and_its_errors(tmp_path):
    d, spec = taskdir.task_spec("t1-navigation")
    assert d.name == "t1-navigation" and spec == json.loads((d / "task.json").read_text())
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "task.json").write_text("{nope")
    with pytest.raises(taskdir.TaskError, match=r"^task .*bad: task.json: line 1, column 2: not valid JSON"):
        taskdir.task_spec(str(bad))
    with pytest.raises(KeyError):
        taskdir.task_spec("no-such-task")
    from treewright.sim.tasks import TaskError  # the simulator's error is the same class

    assert TaskError is taskdir.TaskError


def _sources():
    for p in sorted(SERVER.rglob("*.py")):
        yield p.relative_to(SERVER).as_posix(), p.read_text(encoding="utf-8")


def test_one_reader_of_task_json_and_of_palette_files():
    """task.json is opened only by taskdir, palette files only by bt/palette, the task comment's pattern
    is written once."""
    opens_task_json = re.compile(r"""["']task\.json["']\s*\)?\s*(\.read_text|\.open)|/\s*["']task\.json["']\)\.read""")
    loads_palette = re.compile(r"\bload_palette_file\(")
    for rel, text in _sources():
        if rel != "taskdir.py" and rel not in TASK_JSON_READERS_ELSEWHERE:
            assert not opens_task_json.search(text), rel
            assert "treewright-task\\s" not in text, rel
        if rel != "bt/palette.py":
            assert not loads_palette.search(text), rel
    assert Path(taskdir.__file__).name == "taskdir.py"
