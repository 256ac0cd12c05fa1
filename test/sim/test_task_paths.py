"""Tasks named by a folder path, the TREEWRIGHT_TASKS search path and set_search_path (the editor's
treewright.tasks; through the server: test/lsp/test_task_setting.py), and task.json checked against
schemas/task.schema.json with clear errors."""
from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from treewright import ROOT, SCHEMAS
from treewright import taskdir
from treewright.cli import main
from treewright.sim.api import SimulationError, simulate
from treewright.sim.rules import RULES
from treewright.sim.taskschema import schema, unknown_keywords, validate
from treewright.sim.tasks import WORLD_KINDS, TaskError, load_task
from treewright.taskdir import set_search_path, task_dir, task_ids

T1 = ROOT / "tasks" / "t1-navigation"
REF = (T1 / "reference.xml").read_text()
BUILTIN = sorted(p.parent.name for p in (ROOT / "tasks").glob("*/task.json"))


@pytest.fixture(autouse=True)
def _clean_search_path(monkeypatch):
    monkeypatch.delenv(taskdir.ENV, raising=False)
    set_search_path(None)
    yield
    set_search_path(None)


def copy_task(dest: Path, src: Path = T1) -> Path:
    shutil.copytree(src, dest)
    return dest


def write_spec(folder: Path, spec) -> Path:
    (folder / "task.json").write_text(spec if isinstance(spec, str) else json.dumps(spec, indent=1), encoding="utf-8")
    return folder


# ---- naming a task by its folder -------------------------------------------------------------

def test_a_task_copied_outside_the_repo_is_simulated_by_its_path(tmp_path):
    d = copy_task(tmp_path / "my-nav")
    assert ROOT not in d.parents
    rep = simulate(REF, str(d), seeds=[1])
    assert rep.passed, rep.reason
    assert rep.task_id == "my-nav"  # the folder's name, not the path
    t = load_task(str(d))
    assert t.id == "my-nav" and t.dir == d.resolve()
    assert t.palette_path == d.resolve() / "palette.xml"  # the folder's own palette, not tasks/'s
    assert "my-nav" not in task_ids()  # a path-named task is not added to the IDs


def test_a_relative_path_and_the_task_json_file_name_the_folder(tmp_path, monkeypatch):
    copy_task(tmp_path / "rel-task")
    monkeypatch.chdir(tmp_path)
    assert task_dir("./rel-task") == tmp_path.resolve() / "rel-task"
    assert task_dir("rel-task") == tmp_path.resolve() / "rel-task"  # not an ID anywhere: a folder here
    assert task_dir("rel-task/task.json") == tmp_path.resolve() / "rel-task"
    assert load_task("./rel-task").id == "rel-task"


def test_the_path_tasks_own_palette_is_the_one_checked(tmp_path):
    d = copy_task(tmp_path / "renamed")
    pal = (d / "palette.xml").read_text().replace('"MoveTo"', '"GoTo"')
    assert pal != (d / "palette.xml").read_text()
    (d / "palette.xml").write_text(pal)
    rep = simulate(REF, str(d), seeds=[1])
    assert rep.invalid and any("MoveTo" in x["message"] for x in rep.diagnostics)
    assert simulate(REF, "t1-navigation", seeds=[1]).passed  # the built-in is untouched


def test_simulate_cli_takes_a_folder(tmp_path, capsys):
    d = copy_task(tmp_path / "cli-nav")
    rc = main(["simulate", "--task", str(d), "--seed", "1", str(T1 / "reference.xml")])
    out = capsys.readouterr().out
    assert rc == 0, out
    assert out.startswith("cli-nav: PASS")


def test_generate_cli_takes_a_folder(tmp_path, capsys):
    """The task (its text and palette) is read before the model is loaded: with a model that does not
    exist, a folder task gets as far as the model, a missing folder stops at the task."""
    d = copy_task(tmp_path / "gen-nav")
    nomodel = str(tmp_path / "no-model")
    assert main(["generate", "--task", str(d), "--model", nomodel, "-q"]) == 2
    err = capsys.readouterr().err
    assert "no-model" in err and "unknown task" not in err
    assert main(["generate", "--task", str(tmp_path / "missing"), "--model", nomodel, "-q"]) == 2
    err = capsys.readouterr().err
    assert "unknown task" in err and "no folder" in err


# ---- search path: TREEWRIGHT_TASKS and treewright.tasks -------------------------------------------

def test_treewright_tasks_env_adds_ids_after_the_builtin_ones(tmp_path, monkeypatch):
    a, b = tmp_path / "a", tmp_path / "b"
    copy_task(a / "extra-nav")
    copy_task(b / "t1-navigation", ROOT / "tasks" / "t6-manipulator-exploration")  # shadowed by the built-in
    (b / "not-a-task").mkdir()
    monkeypatch.setenv(taskdir.ENV, os.pathsep.join([str(a), str(b), str(tmp_path / "gone")]))
    assert task_ids() == sorted(BUILTIN + ["extra-nav"])
    assert task_dir("extra-nav") == a / "extra-nav"
    assert task_dir("t1-navigation") == ROOT / "tasks" / "t1-navigation"  # tasks/ comes first
    rep = simulate(REF, "extra-nav", seeds=[1])
    assert rep.passed and rep.task_id == "extra-nav"


def test_set_search_path_is_searched_after_the_env(tmp_path, monkeypatch):
    env, setting = tmp_path / "env", tmp_path / "setting"
    copy_task(env / "same-id")
    copy_task(setting / "same-id", ROOT / "tasks" / "t6-manipulator-exploration")
    copy_task(setting / "only-setting")
    monkeypatch.setenv(taskdir.ENV, str(env))
    set_search_path([str(setting)])
    assert task_dir("same-id") == env / "same-id"
    assert task_dir("only-setting") == setting / "only-setting"
    assert {"same-id", "only-setting"} <= set(task_ids())
    set_search_path([])
    with pytest.raises(KeyError):
        task_dir("only-setting")


# ---- unknown tasks and traversal --------------------------------------------------------------

def test_unknown_task_names_the_ids_and_the_folder_form():
    with pytest.raises(TaskError) as e:
        load_task("t0-nothing")
    msg = str(e.value)
    assert "unknown task 't0-nothing'" in msg and "t1-navigation" in msg and "t9-multi-station-assembly" in msg
    assert "folder path holding task.json" in msg
    with pytest.raises(SimulationError, match="unknown task"):
        simulate(REF, "t0-nothing")


@pytest.mark.parametrize("name", ["../tasks/t1-navigation", "t1-navigation/../t1-navigation", "../../etc"])
def test_a_traversal_id_does_not_escape_into_tasks(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # from here none of these is a real folder with task.json
    with pytest.raises(TaskError) as e:
        load_task(name)
    msg = str(e.value)
    assert "is not a task ID" in msg and "without '/' or '..'" in msg and "folder holding task.json" in msg


def test_a_real_relative_folder_with_dotdot_is_accepted(tmp_path, monkeypatch):
    copy_task(tmp_path / "up-nav")
    (tmp_path / "sub").mkdir()
    monkeypatch.chdir(tmp_path / "sub")
    assert load_task("../up-nav").id == "up-nav"


def test_a_folder_without_task_json_says_so(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(TaskError, match="holds no task.json"):
        load_task(str(tmp_path / "empty"))


# ---- task.json checked against the schema --------------------------------------------------------

def spec_of(**changes) -> dict:
    spec = json.loads((T1 / "task.json").read_text())
    for k, v in changes.items():
        if v is None:
            spec.pop(k)
        else:
            spec[k] = v
    return spec


def bad_task(tmp_path, spec) -> str:
    return str(write_spec(copy_task(tmp_path / "bad"), spec))


def test_missing_world_is_a_clear_error(tmp_path):
    d = bad_task(tmp_path, spec_of(world=None))
    with pytest.raises(TaskError) as e:
        load_task(d)
    assert str(e.value) == f"task {d}: task.json: (top level): missing required key 'world'"
    with pytest.raises(SimulationError, match="missing required key 'world'"):
        simulate(REF, d, seeds=[1])


@pytest.mark.parametrize("changes, where, what", [
    ({"seeds": "1,2"}, "seeds", "must be an array, not a string"),
    ({"time_budget_s": -5}, "time_budget_s", "must be more than 0"),
    ({"world": {"kind": "navigation", "start": [0, 0]}}, "world.start", "must have at least 3 items, not 2"),
    ({"world": {"kind": "teleport"}}, "world.kind", '"teleport" is not one of: "navigation"'),
    ({"world": {"kind": "navigation", "obstacles_per_seed": 1.5}}, "world.obstacles_per_seed", "must be an integer"),
    ({"rule": {"kind": "ordered_visits"}}, "rule", "missing required key 'locations'"),
    ({"rule": {"kind": "ordered_visits", "locations": [[0, "a"]]}}, "rule.locations[0][1]", "must be a number, not a string"),
    ({"world": {"kind": "assembly", "locations": {"Park": [0, 0, 0]}, "scenarios": {"1": {"fail": {"action": "Fly"}}}}},
     "world.scenarios.1.fail.action", '"Fly" is not one of'),
])
def test_a_wrong_type_or_value_says_where_and_what(tmp_path, changes, where, what):
    d = bad_task(tmp_path, spec_of(**changes))
    with pytest.raises(TaskError) as e:
        load_task(d)
    msg = str(e.value)
    assert msg.startswith(f"task {d}: task.json: {where}: "), msg
    assert what in msg, msg


def test_not_json_gives_line_and_column(tmp_path):
    d = bad_task(tmp_path, '{\n  "world": {"kind": "navigation"},\n  "rule": {"kind": "ordered_visits",}\n}\n')
    with pytest.raises(TaskError) as e:
        load_task(d)
    assert str(e.value).startswith(f"task {d}: task.json: line 3, column 37: not valid JSON: Expecting property name")
    d2 = write_spec(Path(d), "[1, 2]")
    with pytest.raises(TaskError, match=r"task.json: \(top level\): must be an object, not an array"):
        load_task(str(d2))


def test_an_id_task_with_a_bad_task_json_names_the_id(tmp_path, monkeypatch):
    write_spec(copy_task(tmp_path / "broken-nav"), spec_of(rule={"kind": "nope"}))
    monkeypatch.setenv(taskdir.ENV, str(tmp_path))
    with pytest.raises(TaskError, match=r"^task broken-nav: task.json: rule.kind: \"nope\" is not one of: "):
        load_task("broken-nav")


def test_the_schema_describes_all_nine_tasks():
    sch = schema()
    assert sch["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert json.loads((SCHEMAS / "task.schema.json").read_text()) == sch
    assert unknown_keywords() == set()  # validate() interprets every keyword the schema uses
    files = sorted((ROOT / "tasks").glob("*/task.json"))
    assert len(files) == 9
    for f in files:
        assert validate(json.loads(f.read_text())) == [], f
        assert load_task(f.parent.name).spec["world"]["kind"] in WORLD_KINDS
    # the schema's kinds are exactly the simulator's
    assert sch["$defs"]["world"]["properties"]["kind"]["enum"] == list(WORLD_KINDS)
    assert sch["$defs"]["rule"]["properties"]["kind"]["enum"] == list(RULES)
    assert all(f"world_{k}" in sch["$defs"] for k in WORLD_KINDS)
    assert all(f"rule_{k}" in sch["$defs"] for k in RULES)


def test_the_schema_is_valid_json_schema_and_every_task_follows_it():
    import jsonschema

    jsonschema.Draft202012Validator.check_schema(schema())
    for f in sorted((ROOT / "tasks").glob("*/task.json")):
        jsonschema.validate(json.loads(f.read_text()), schema(), cls=jsonschema.Draft202012Validator)
