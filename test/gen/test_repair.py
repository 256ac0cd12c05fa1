"""The repair loop repairs: a re-prompt with the validator's diagnostics, or with the simulator's
verdict, turns a broken or failing tree into one that passes the task. The model is the tiny offline
one, taught (by full fine-tuning) to answer the first prompt with a bad tree and the repair prompt the
loop builds with a good one; the loop's own prompt text is what the model is taught on, so the test
fails when the loop does not send the diagnostics or the verdict back."""
from pathlib import Path

import pytest

from tiny import memorize_pairs
from treewright import ROOT
from treewright.gen.api import GenerationRequest, generate

TASK = "t1-navigation"
GOOD = (ROOT / "tasks" / TASK / "reference.xml").read_text(encoding="utf-8").strip()
# valid XML, but one MoveTo lacks its required y: an error the static fixes cannot mend (no value to invent)
BROKEN = GOOD.replace('<MoveTo x="4" y="7"/>', '<MoveTo x="4"/>')
# valid, but visits the locations in the wrong order: the simulator fails it
WRONG_ORDER = GOOD.replace('<MoveTo x="2" y="3"/>', "@").replace('<MoveTo x="4" y="7"/>', '<MoveTo x="2" y="3"/>').replace(
    "@", '<MoveTo x="4" y="7"/>')


def _request(model, **kw):
    kw = {"repair": 1, "samples": 1, "draft": False} | kw  # the model's trees and their edits, not the draft
    return GenerationRequest(task_id=TASK, model=str(model), simulate=True, sim_seeds=[1],
                             constrain=False, max_new_tokens=220, shots=0, **kw)


@pytest.mark.parametrize("bad,needle", [(BROKEN, "BT101"), (WRONG_ORDER, "in simulation")],
                         ids=["validator", "simulator"])
def test_a_repair_prompt_turns_a_bad_tree_into_a_passing_one(tiny_model_dir, tmp_path, bad, needle):
    assert bad != GOOD
    # phase 1: a model that always answers the bad tree; the loop's repair prompt is recorded
    m1 = memorize_pairs(tiny_model_dir, tmp_path / "m1", [(_first_prompt(tiny_model_dir), bad)])
    r1 = generate(_request(m1, verdict_edits=False))  # the model's own repair, not the order edit (test below)
    assert not r1.ok and len(r1.attempts) == 2
    repair_prompt = r1.attempts[1].prompt
    assert needle in repair_prompt and bad.splitlines()[2].strip() in repair_prompt  # the answer and its problem go back
    # phase 2: the same model, also taught to answer that repair prompt with the good tree
    m2 = memorize_pairs(tiny_model_dir, tmp_path / "m2", [(r1.prompt, bad), (repair_prompt, GOOD)])
    r2 = generate(_request(m2, verdict_edits=False))
    first, second = r2.attempts
    assert first.raw.strip() == bad and (first.errors > 0 or first.simulation["passed"] is False)
    assert second.repair == 1 and second.errors == 0 and second.simulation["passed"] is True
    assert r2.ok and r2.text.strip() == GOOD and r2.simulation["passed"]
    assert "repair attempt 1" in r2.selection["reason"]


def test_the_simulators_order_verdict_edits_a_wrong_order_tree_into_a_passing_one(tiny_model_dir, tmp_path):
    """A model that always answers the wrong order: the search moves the branch the verdict names (no model
    call), re-simulates, and returns the edited tree; the edit touches only the moved lines; with
    verdict_edits=False the tree stays failing."""
    m = memorize_pairs(tiny_model_dir, tmp_path / "m", [(_first_prompt(tiny_model_dir), WRONG_ORDER)])
    off = generate(_request(m, verdict_edits=False, repair=0))
    assert not off.ok and off.text.strip() == WRONG_ORDER and off.selection["edits"] == []
    r = generate(_request(m, repair=0))
    assert len(r.attempts) == 1 and r.attempts[0].raw.strip() == WRONG_ORDER  # one decode, then edits
    assert r.ok and r.simulation["passed"] and r.text.strip() == GOOD
    assert r.selection["edits"] == ['moved <MoveTo x="2" y="3"/> before <MoveTo x="4" y="7"/>']
    assert "edited by the simulator's verdict" in r.selection["reason"]
    assert sorted(r.text.splitlines()) == sorted(WRONG_ORDER.splitlines())  # lines moved, none rewritten
    # a batch: the first round's edited tree passes, so no second round is decoded
    rb = generate(_request(m, repair=0, samples=2, rounds=3))
    assert rb.ok and rb.selection["rounds"] == 1 and rb.selection["of"] == 2 and len(rb.attempts) == 2
    # without the edits nothing passes: every round is decoded (other seeds, every row sampled), then it stops
    rn = generate(_request(m, repair=0, samples=2, rounds=3, verdict_edits=False))
    assert not rn.ok and rn.selection["rounds"] == 3 and rn.selection["of"] == 6
    assert [a.sample for a in rn.attempts] == [0, 1, 2, 3, 4, 5] and all(a.repair == 0 for a in rn.attempts)
    assert [a.raw.strip() == WRONG_ORDER for a in rn.attempts].count(True) >= 1  # round 1's greedy row


def _first_prompt(model_dir: Path) -> str:
    from treewright.bt.palette import Palette
    from treewright.gen import prompts as P
    from treewright.gen.backend import get_model
    import json

    task = json.loads((ROOT / "tasks" / TASK / "task.json").read_text())
    pal = Palette.from_files([ROOT / "tasks" / TASK / "palette.xml"])
    lm = get_model(str(model_dir))
    return P.build_prompt(P.PromptParts(task["zero_shot_task"], pal), lm.prompt_style, lm.tokenizer)
