"""The held-out task variants in docs/eval/variants (other values, names, limits and wording than
the nine tasks): each is a valid task, found through TREEWRIGHT_TASKS, whose reference tree passes
its simulation, and none of them is in the data engine's training data."""
import json

from treewright import ROOT
from treewright.gen import dataengine as E
from treewright.gen.data import _ngrams, _task_words

VARIANTS = ROOT / "docs" / "eval" / "variants"


def test_every_variant_is_a_task_its_reference_solves(monkeypatch):
    from treewright import taskdir
    from treewright.sim import api

    monkeypatch.setenv("TREEWRIGHT_TASKS", str(VARIANTS))
    ids = sorted(p.name for p in VARIANTS.iterdir() if (p / "task.json").is_file())
    assert len(ids) == 10 and set(ids) <= set(taskdir.task_ids())
    for tid in ids:
        ref = (VARIANTS / tid / "reference.xml").read_text()
        rep = api.simulate(ref, tid, seeds=[2])
        assert rep.passed, (tid, rep.reason)
        wrong = ref.replace("<Sequence>", "<Sequence>\n<ForceFailure><AlwaysSuccess/></ForceFailure>", 1)
        assert wrong != ref and not api.simulate(wrong, tid, seeds=[2]).passed, tid


def test_variants_are_not_in_the_training_data():
    texts = [json.loads((p / "task.json").read_text())["zero_shot_task"] for p in VARIANTS.iterdir() if p.is_dir()]
    # no engine description shares 10 words in a row with a variant (short phrases such as "no grasp is
    # found after three observations" are ordinary words and may meet by chance)
    grams = set().union(*[_ngrams(_task_words(t), 10) for t in texts])
    exs, _ = E.build(300, 100, seed=7)
    assert not any(_ngrams(_task_words(e["description"]), 10) & grams for e in exs)
