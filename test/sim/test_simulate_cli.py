"""`treewright simulate`: exit codes, text and JSON output, the report directory."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest
from PIL import Image

from treewright import ROOT
from treewright.cli import main

REF = ROOT / "tasks" / "t6-manipulator-exploration" / "reference.xml"  # the cheapest task to simulate


def test_reference_exits_0_and_writes_the_report(tmp_path, capsys):
    out = tmp_path / "rep"
    rc = main(["simulate", "--task", "t6-manipulator-exploration", "--seed", "1", "--seed", "4",
               "--report", str(out), str(REF)])
    text = capsys.readouterr().out
    assert rc == 0, text
    assert "PASS" in text and "seed 4: pass" in text
    rep = json.loads((out / "report.json").read_text())
    assert rep["verdict"] == "pass" and [s["seed"] for s in rep["seeds"]] == [1, 4]
    s = rep["seeds"][1]
    assert s["verdict"] == "pass" and s["reason"] and s["final_state"]["horizontal_error_m"] <= 0.05
    lines = {ev["type"]: ev["line"] for ev in s["trace"]}
    assert lines["ApproachTarget"] == 10 and lines["RetryUntilSuccessful"] == 4
    for ev in s["trace"]:
        assert ev["start"] <= (ev["end"] if ev["end"] is not None else ev["start"])
        assert ev["status"] in ("SUCCESS", "FAILURE", "IDLE", "SKIPPED", "RUNNING")
    for name in ("path.png", "camera.png", "seed-1-path.png", "seed-4-camera.png"):
        with Image.open(out / name) as im:
            assert im.size[0] >= 200 and im.getextrema() != ((0, 0), (0, 0), (0, 0))


def test_failing_tree_exits_1_and_names_the_node(tmp_path, capsys):
    f = tmp_path / "t.xml"
    f.write_text('<root BTCPP_format="4"><BehaviorTree ID="M">\n<Sequence>\n<MoveToNewConfiguration/>\n'
                 "<CheckForTarget/>\n<ApproachTarget/>\n</Sequence></BehaviorTree></root>\n")
    rc = main(["simulate", "--task", "t6-manipulator-exploration", "--seed", "4", "--json", str(f)])
    rep = json.loads(capsys.readouterr().out)
    assert rc == 1
    assert rep["verdict"] == "fail" and "never seen" in rep["seeds"][0]["reason"]
    first = rep["failed_nodes"][0]
    assert first["line"] == 4 and first["node"] == "CheckForTarget" and first["seed"] == 4


def test_invalid_tree_exits_2_with_the_validators_diagnostics(tmp_path, capsys):
    f = tmp_path / "bad.xml"
    f.write_text('<root BTCPP_format="4"><BehaviorTree ID="M">\n<Sequence>\n<FlyTo/>\n</Sequence>'
                 "</BehaviorTree></root>\n")
    rc = main(["simulate", "--task", "t6-manipulator-exploration", str(f)])
    err = capsys.readouterr().err
    assert rc == 2
    assert f"{f}:3:" in err and "FlyTo" in err and "not simulated" in err


@pytest.mark.parametrize("argv", [
    ["simulate", "--task", "t0-none", str(REF)],
    ["simulate", "--task", "t6-manipulator-exploration", "/nonexistent/tree.xml"],
    ["simulate", "--task", "t6-manipulator-exploration", "--report", "/proc/no/such/dir", str(REF)],
])
def test_usage_errors_exit_2(argv, capsys):
    assert main(argv) == 2
    assert "treewright simulate:" in capsys.readouterr().err


def test_task_from_a_comment(tmp_path, capsys):
    f = tmp_path / "t.xml"
    f.write_text("<!-- treewright-task: t6-manipulator-exploration -->\n" + REF.read_text())
    assert main(["simulate", "--seed", "3", str(f)]) == 0
    assert "passed under seed 3" in capsys.readouterr().out
    g = tmp_path / "u.xml"
    g.write_text(REF.read_text())
    assert main(["simulate", str(g)]) == 2
    assert "say which task" in capsys.readouterr().err


def test_console_script_and_stdin():
    r = subprocess.run([sys.executable, "-m", "treewright.cli", "simulate", "--task", "t6-manipulator-exploration",
                        "--seed", "2", "-"], input=REF.read_text(), capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "seed 2: pass" in r.stdout
    assert "pybullet build time" not in r.stdout + r.stderr


def test_simulation_writes_nothing_on_stdout(capfd):
    """The language server talks LSP over stdout: PyBullet must not print there (fd level)."""
    from treewright.sim.api import simulate

    rep = simulate(REF.read_text(), "t6-manipulator-exploration", seeds=[1])
    t9 = simulate((ROOT / "tasks/t9-multi-station-assembly/reference.xml").read_text(), "t9-multi-station-assembly",
                  seeds=[2])
    out, _ = capfd.readouterr()
    assert rep.passed and t9.passed
    assert out == ""
