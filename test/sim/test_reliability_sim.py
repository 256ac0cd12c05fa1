"""Issue 15, part 8: simulate sees a file exactly as check does, and refuses what it cannot run sensibly.

- `--time-budget` (simulate, eval, generate, train) is a positive, finite number of seconds;
- simulate judges the file's encoding as check does (UTF-16: BT003, nothing simulated) and runs the
  trees of its <include>s (a tree that passes check never fails with "Can't find a tree");
- SubTree recursion through included files is BT301, at the call of the checked file;
- a task named by a comment in the file is an ID, never a path.
"""
from __future__ import annotations

import pytest

from treewright import ROOT
from treewright.cli import build_parser, main

TASK = "t6-manipulator-exploration"  # the cheapest task to simulate
REF = ROOT / "tasks" / TASK / "reference.xml"
SUB_BODY = """    <Sequence>
      <RetryUntilSuccessful num_attempts="12">
        <Sequence>
          <MoveToNewConfiguration/>
          <CheckForTarget/>
        </Sequence>
      </RetryUntilSuccessful>
      <ApproachTarget/>
    </Sequence>"""


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "0", "-1", "1e400", "soon"])
@pytest.mark.parametrize("command", [["simulate", "--task", TASK], ["eval"], ["generate", "a tree"], ["train"]])
def test_time_budget_must_be_a_positive_finite_number(command, value, capsys):
    with pytest.raises(SystemExit) as e:
        build_parser().parse_args([*command, f"--time-budget={value}", *(["x.xml"] if command[0] == "simulate" else [])])
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert "argument --time-budget:" in err and repr(value) in err
    assert ("positive, finite number of seconds" in err) or ("is not a number of seconds" in err)


def test_time_budget_takes_a_positive_number():
    args = build_parser().parse_args(["simulate", "--task", TASK, "--time-budget", "2.5", "x.xml"])
    assert args.time_budget == 2.5


def test_simulate_refuses_a_utf16_file_as_check_does(tmp_path, capsys):
    f = tmp_path / "wide.xml"
    f.write_bytes(REF.read_text().encode("utf-16"))
    assert main(["check", "--task", TASK, str(f)]) == 1
    assert f"{f}:1:1: error BT003" in capsys.readouterr().out
    assert main(["simulate", "--task", TASK, "--seed", "1", str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}:1:1: error BT003" in err and "not simulated" in err


def test_simulate_runs_the_trees_of_included_files(tmp_path, capsys):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "sub.xml").write_text(
        f'<root BTCPP_format="4">\n  <BehaviorTree ID="Search">\n{SUB_BODY}\n  </BehaviorTree>\n</root>\n')
    f = tmp_path / "main.xml"
    f.write_text('<root BTCPP_format="4" main_tree_to_execute="MainTree">\n  <include path="lib/sub.xml"/>\n'
                 '  <BehaviorTree ID="MainTree">\n    <SubTree ID="Search"/>\n  </BehaviorTree>\n</root>\n')
    assert main(["check", "--task", TASK, str(f)]) == 0
    capsys.readouterr()
    assert main(["simulate", "--task", TASK, "--seed", "1", str(f)]) == 0
    out = capsys.readouterr().out
    assert "PASS" in out and "Can't find a tree" not in out


def test_a_main_tree_in_an_included_file_runs(tmp_path, capsys):
    (tmp_path / "all.xml").write_text(
        f'<root BTCPP_format="4">\n  <BehaviorTree ID="MainTree">\n{SUB_BODY}\n  </BehaviorTree>\n</root>\n')
    f = tmp_path / "main.xml"
    f.write_text('<root BTCPP_format="4" main_tree_to_execute="MainTree">\n  <include path="all.xml"/>\n</root>\n')
    assert main(["check", "--task", TASK, str(f)]) == 0  # no BT015: BT.CPP runs an included main tree
    capsys.readouterr()
    assert main(["simulate", "--task", TASK, "--seed", "1", str(f)]) == 0
    assert "PASS" in capsys.readouterr().out


def recursive_files(tmp_path):
    (tmp_path / "inc.xml").write_text(
        '<root BTCPP_format="4">\n  <BehaviorTree ID="B">\n    <Sequence>\n      <SubTree ID="C"/>\n'
        '    </Sequence>\n  </BehaviorTree>\n  <BehaviorTree ID="C">\n    <SubTree ID="A"/>\n  </BehaviorTree>\n</root>\n')
    f = tmp_path / "main.xml"
    f.write_text('<root BTCPP_format="4" main_tree_to_execute="A">\n  <include path="inc.xml"/>\n'
                 '  <BehaviorTree ID="A">\n    <Sequence>\n      <AlwaysSuccess/>\n      <SubTree ID="B"/>\n'
                 '    </Sequence>\n  </BehaviorTree>\n</root>\n')
    return f


def test_subtree_recursion_through_included_files_is_bt301(tmp_path, capsys):
    f = recursive_files(tmp_path)
    assert main(["check", str(f)]) == 1
    out = capsys.readouterr().out
    assert (f"{f}:6:20: error BT301: Recursive SubTree: A -> B -> C -> A (B from inc.xml, C from inc.xml)."
            in out)
    assert main(["simulate", "--task", TASK, "--seed", "1", str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}:6:20: error BT301" in err and "not simulated" in err


def test_recursion_only_inside_included_files_is_reported_at_the_call_into_it(tmp_path, capsys):
    (tmp_path / "inc.xml").write_text(
        '<root BTCPP_format="4">\n  <BehaviorTree ID="B"><SubTree ID="C"/></BehaviorTree>\n'
        '  <BehaviorTree ID="C"><SubTree ID="B"/></BehaviorTree>\n</root>\n')
    f = tmp_path / "main.xml"
    f.write_text('<root BTCPP_format="4" main_tree_to_execute="A">\n  <include path="inc.xml"/>\n'
                 '  <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>\n</root>\n')
    assert main(["check", str(f)]) == 1
    assert f"{f}:3:37: error BT301: Recursive SubTree: B -> C -> B (B from inc.xml, C from inc.xml)" in capsys.readouterr().out


def test_a_task_named_in_the_file_must_be_an_id(tmp_path, capsys):
    d = tmp_path / "tasks" / "mine"
    d.mkdir(parents=True)
    for name in ("task.json", "palette.xml"):
        (d / name).write_bytes((ROOT / "tasks" / TASK / name).read_bytes())
    f = d / "sub" / "tree.xml"
    f.parent.mkdir()
    f.write_text("<!-- treewright-task: .. -->\n" + REF.read_text())
    assert main(["simulate", "--seed", "1", str(f)]) == 2
    err = capsys.readouterr().err
    assert "the comment <!-- treewright-task: .. --> must name a task ID" in err and "--task DIR" in err


def test_a_task_id_with_dots_or_slashes_that_is_no_folder_is_refused(capsys):
    assert main(["check", "--task", "../tasks/t1", str(REF)]) == 2
    err = capsys.readouterr().err
    assert "'../tasks/t1' is not a task ID" in err and "folder holding task.json" in err
