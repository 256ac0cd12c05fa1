"""`treewright eval --descriptions CASES.json`: generation on descriptions with palettes of their own, judged
by validity, named actions, structure cues and values (with the tiny offline model)."""
import json
import subprocess
import sys

import pytest

from treewright.bt.palette import Palette
from treewright.eval.openset import OpenSetError, load_cases, run_open
from treewright.gen.rank import coverage

PAL = ('<root BTCPP_format="4"><TreeNodesModel><Action ID="OpenGripper"/><Action ID="MoveTo">'
       '<input_port name="x" type="int"/></Action><Condition ID="IsHolding"/></TreeNodesModel></root>')


def _cases(tmp_path):
    (tmp_path / "pal").mkdir()
    (tmp_path / "pal" / "arm.xml").write_text(PAL)
    cases = {"cases": [
        {"id": "retry", "palette": "pal/arm.xml",
         "description": 'Move to 4 and open the gripper, with up to 3 attempts. Use "MoveTo", "OpenGripper".'},
        {"id": "alt", "palette": "pal/arm.xml",
         "description": 'If it is holding, open the gripper, otherwise move to 7. Actions: "IsHolding", "OpenGripper", "MoveTo"'},
    ]}
    f = tmp_path / "cases.json"
    f.write_text(json.dumps(cases))
    return f


def test_each_case_is_generated_and_judged_by_the_descriptions_words(tmp_path, tiny_model_dir):
    f = _cases(tmp_path)
    rep = run_open(f, tmp_path / "out", samples=2, model=str(tiny_model_dir))
    assert [r["id"] for r in rep["rows"]] == ["retry", "alt"]
    pal = Palette.from_files([str(tmp_path / "pal" / "arm.xml")])
    for r, c in zip(rep["rows"], load_cases(f)):
        cov = coverage(c.description, pal, r["tree"])  # the report is the judge's verdict on the returned tree
        assert (r["actions_missing"], r["cues_missing"], r["values_missing"]) == \
               (cov.actions_missing, cov.cues_missing, cov.values_missing)
    assert rep["rows"][0]["cues"] == ["RetryUntilSuccessful num_attempts=3"]
    assert rep["rows"][1]["cues"] == ["an alternative for 'otherwise/on failure'"]
    assert {a.lower() for a in rep["rows"][1]["actions"]} == {"isholding", "opengripper", "moveto"}
    s = rep["summary"]
    assert s["cases"] == 2 and s["cues"][1] == 2 and s["actions"][1] == 5
    assert s["valid"] == sum(r["valid"] for r in rep["rows"])
    md = (tmp_path / "out" / "open.md").read_text()
    assert f"valid (no validator error): **{s['valid']}/2**" in md and "| retry |" in md
    assert json.loads((tmp_path / "out" / "open.json").read_text())["summary"] == s


def test_a_bad_cases_file_is_one_clear_line(tmp_path):
    bad = tmp_path / "c.json"
    bad.write_text('{"cases": [{"id": "a", "description": "x", "palette": "nope.xml"}]}')
    with pytest.raises(OpenSetError, match="palette file nope.xml not found next to the cases file"):
        load_cases(bad)
    bad.write_text('{"cases": []}')
    with pytest.raises(OpenSetError, match="expected"):
        load_cases(bad)
    p = subprocess.run([sys.executable, "-m", "treewright", "eval", "--descriptions", str(bad), "-o", str(tmp_path / "o")],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "Traceback" not in p.stderr and "expected" in p.stderr
