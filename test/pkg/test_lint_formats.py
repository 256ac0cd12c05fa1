"""`treewright check --format sarif` (validated against the SARIF 2.1.0 JSON Schema) and `--format github`
(workflow annotations): the formats a CI reads, one result per finding, with file, line and column."""
import json
import re
from pathlib import Path

import jsonschema

from treewright import cli
from treewright.lint.github import annotation
from treewright.lint.rules import RULES
from treewright.lint.sarif import sarif_log

from conftest import REPO

SCHEMA = json.loads((Path(__file__).parent / "data" / "sarif-schema-2.1.0.json").read_text())
BROKEN = (REPO / "examples" / "broken-navigation.xml").read_text()
NAV2 = REPO / "test" / "data" / "nav2"


def _check(capsys, *args):
    rc = cli.main(["check", *map(str, args)])
    out = capsys.readouterr()
    return rc, out.out, out.err


def _trees(tmp_path):
    (tmp_path / "trees").mkdir()
    (tmp_path / "trees" / "broken nav.xml").write_text(BROKEN)
    (tmp_path / "ok.xml").write_text((REPO / "tasks" / "t1-navigation" / "reference.xml").read_text())
    return ["trees/broken nav.xml", "ok.xml"]


def test_sarif_is_valid_and_has_one_result_per_finding(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    files = _trees(tmp_path)
    rc_json, out_json, _ = _check(capsys, "--task", "t1-navigation", "--format", "json", *files)
    findings = json.loads(out_json)
    rc, out, err = _check(capsys, "--task", "t1-navigation", "--format", "sarif", *files)
    assert rc == rc_json == 1 and err == ""
    log = json.loads(out)
    jsonschema.Draft4Validator(SCHEMA).validate(log)
    (run,) = log["runs"]
    rules = run["tool"]["driver"]["rules"]
    assert run["tool"]["driver"]["name"] == "Treewright" and {r["id"] for r in rules} >= set(RULES)
    for r in rules:
        assert r["help"]["text"] and r["help"]["markdown"] and r["shortDescription"]["text"]
        assert r["defaultConfiguration"]["level"] in ("error", "warning", "note")
    assert len(run["results"]) == len(findings) > 0
    level = {"error": "error", "warning": "warning", "information": "note", "hint": "note"}
    for res, f in zip(run["results"], findings):
        assert res["ruleId"] == f["code"] and rules[res["ruleIndex"]]["id"] == f["code"]
        assert res["level"] == level[f["severity"]] and res["message"]["text"] == f["message"]
        (loc,) = res["locations"]
        assert loc["physicalLocation"]["artifactLocation"] == {"uri": "trees/broken%20nav.xml", "uriBaseId": "%SRCROOT%"}
        assert loc["physicalLocation"]["region"] == {"startLine": f["line"], "startColumn": f["column"],
                                                     "endLine": f["end_line"], "endColumn": f["end_column"]}
    bt030 = next(r for r in run["results"] if r["ruleId"] == "BT030")
    assert bt030["locations"][0]["physicalLocation"]["region"]["startLine"] == 7
    assert bt030["properties"]["fixes"] == ["Rename to MoveTo", "Remove <moveTo>"]
    assert run["originalUriBaseIds"]["%SRCROOT%"]["uri"] == tmp_path.resolve().as_uri() + "/"
    assert next(r for r in rules if r["id"] == "BT030")["defaultConfiguration"]["level"] == "error"
    assert next(r for r in rules if r["id"] == "BT047")["defaultConfiguration"]["level"] == "note"


def test_sarif_of_a_clean_tree_and_of_a_file_outside_the_folder(tmp_path, monkeypatch, capsys):
    (tmp_path / "here").mkdir()
    monkeypatch.chdir(tmp_path / "here")
    rc, out, _ = _check(capsys, "--palette", NAV2 / "nav2_tree_nodes.xml", "--format", "sarif",
                        NAV2 / "navigate_to_pose_w_replanning_and_recovery.xml")
    log = json.loads(out)
    jsonschema.Draft4Validator(SCHEMA).validate(log)
    assert rc == 0 and not [r for r in log["runs"][0]["results"] if r["level"] == "error"]
    (tmp_path / "t.xml").write_text(BROKEN)
    log = sarif_log([{"file": str(tmp_path / "t.xml"), "line": 1, "column": 1, "end_line": 1, "end_column": 2,
                      "severity": "hint", "code": "BT999", "message": "m", "fixes": []}])
    jsonschema.Draft4Validator(SCHEMA).validate(log)
    res = log["runs"][0]["results"][0]
    assert res["locations"][0]["physicalLocation"]["artifactLocation"] == {"uri": (tmp_path / "t.xml").as_uri()}
    assert log["runs"][0]["tool"]["driver"]["rules"][res["ruleIndex"]]["id"] == "BT999" and res["level"] == "note"


def test_github_annotations(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    files = _trees(tmp_path)
    findings = json.loads(_check(capsys, "--task", "t1-navigation", "--format", "json", *files)[1])
    rc, out, err = _check(capsys, "--task", "t1-navigation", "--format", "github", *files)
    lines = out.splitlines()
    assert rc == 1 and len(lines) == len(findings) and "1 file" not in out and "2 files: 4 errors" in err
    pattern = re.compile(r"^::(error|warning|notice) file=([^,]+),line=(\d+),col=(\d+),endLine=(\d+)(,endColumn=(\d+))?,"
                         r"title=(BT\d{3})::(.+)$")
    for line, f in zip(lines, findings):
        m = pattern.match(line)
        assert m, line
        assert m.group(2) == f["file"] and (int(m.group(3)), int(m.group(4))) == (f["line"], f["column"])
        assert m.group(8) == f["code"] and m.group(9).startswith(f["message"].replace("%", "%25"))
    assert "::error file=trees/broken nav.xml,line=7,col=8,endLine=7,endColumn=14,title=BT030::Node not recognized: moveTo" in out
    assert "(fix: Rename to MoveTo | Remove <moveTo>)" in out
    assert any(line.startswith("::warning ") and "title=BT012" in line for line in lines)


def test_github_escapes_what_the_runner_would_misread():
    line = annotation({"file": "a,b:c.xml", "line": 2, "column": 3, "end_line": 4, "end_column": 1,
                       "severity": "information", "code": "BT020", "message": "50% done\nnext line", "fixes": []})
    assert line == "::notice file=a%2Cb%3Ac.xml,line=2,col=3,endLine=4,title=BT020::50%25 done%0Anext line"


def test_rules_are_the_readme_table():
    readme = (REPO / "README.md").read_text()
    table = []
    for line in readme.splitlines():
        if re.match(r"^\| BT\d{3} \|", line):
            parts = [p.strip() for p in line.strip().strip("|").split("|")]
            table.append((parts[0], " | ".join(parts[1:-1]), parts[-1]))  # BT200's text holds a '|'
    assert [c for c, _, _ in table] == list(RULES)
    for code, what, fixes in table:
        assert RULES[code].what == what and RULES[code].fixes == fixes, code


def test_readme_workflow_checks_a_nav2_style_repository(tmp_path):
    """The `treewright` steps of README's example workflow, run as the runner would (bash -e) on a
    repository laid out like Nav2: annotations, then a SARIF file that validates."""
    import os
    import shutil
    import subprocess
    import sys

    import yaml

    readme = (REPO / "README.md").read_text()
    block = readme.split("# .github/workflows/behavior-trees.yml\n", 1)[1].split("```", 1)[0]
    steps = yaml.safe_load(block)["jobs"]["treewright"]["steps"]
    runs = [s["run"] for s in steps if "run" in s and s["run"].startswith("treewright ")]
    assert len(runs) == 2
    (tmp_path / "nav2_behavior_tree").mkdir()
    shutil.copy(NAV2 / "nav2_tree_nodes.xml", tmp_path / "nav2_behavior_tree")
    trees = tmp_path / "nav2_bt_navigator" / "behavior_trees"
    trees.mkdir(parents=True)
    for f in NAV2.glob("navigate_*.xml"):
        shutil.copy(f, trees)
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    p = subprocess.run(["bash", "-e", "-c", runs[0]], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert p.returncode == 0 and "::warning file=nav2_bt_navigator/behavior_trees/" in p.stdout, p.stderr
    assert "::error" not in p.stdout
    typo = (NAV2 / "navigate_to_pose_w_replanning_and_recovery.xml").read_text().replace("<ComputePathToPose ",
                                                                                        "<ComputePathToPos ")
    assert "<ComputePathToPos " in typo
    (trees / "broken.xml").write_text(typo)  # a Nav2 node misspelled
    p = subprocess.run(["bash", "-e", "-c", runs[0]], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert p.returncode == 1 and "::error file=nav2_bt_navigator/behavior_trees/broken.xml,line=27,col=16" in p.stdout
    p = subprocess.run(["bash", "-e", "-c", runs[1]], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr  # errors found (exit 1) still give the file to upload
    log = json.loads((tmp_path / "treewright.sarif").read_text())
    jsonschema.Draft4Validator(SCHEMA).validate(log)
    errors = [r for r in log["runs"][0]["results"] if r["level"] == "error"]
    assert [e["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] for e in errors] == \
        ["nav2_bt_navigator/behavior_trees/broken.xml"]
