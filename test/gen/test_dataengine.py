"""The data engine: every tree valid for its palette, values taken from the description, the nine
evaluation tasks kept out, the build reproducible from its seed, and each world idiom's tree doing
the job of its task variant in the simulator."""
import random
import re

import pytest

from treewright.check import check_text
from treewright.gen import dataengine as E
from treewright.gen.data import LeakGuard, data_hash
from treewright.gen.train import palette_from_xml


def _errors(diags):
    return [d for d in diags if int(d.severity) == 1]


@pytest.fixture(scope="module")
def world():
    return E.world_examples(400, seed=11)


def test_every_family_is_built_and_every_tree_is_valid(world):
    fams = {e.family.split("+")[0] for e in world}
    assert fams == set(E.WORLD_FAMILIES)
    assert any(e.family.endswith("+renamed") for e in world)
    assert {e.style for e in world} == {"paper", "short"}
    for e in world:
        d = e.to_dict()
        _, diags = check_text(d["tree"], palette_from_xml(d["palette"]))
        assert not _errors(diags), (e.family, d["tree"], _errors(diags)[0].message)


def test_tree_values_come_from_the_description(world):
    """Every coordinate, count and label in a tree is written in its description (digits or words)."""
    words = {v: str(k) for k, v in E.NUMBER_WORDS.items()}
    for e in world:
        desc = e.description
        nums = set(re.findall(r"-?\d+", desc)) | {words[w] for w in re.findall(r"[a-z]+", desc.lower()) if w in words}
        for attr, val in re.findall(r'(\w+)="([^"]*)"', e.tree):
            if attr in ("BTCPP_format", "main_tree_to_execute", "ID", "from", "to"):
                continue
            if re.fullmatch(r"-?\d+", val):
                assert val in nums or val == "-1", (e.family, attr, val, desc)
            else:
                assert val.lower() in desc.lower(), (e.family, attr, val, desc)


def test_the_evaluation_tasks_stay_out_and_the_build_is_reproducible():
    guard = LeakGuard()
    a, stats = E.build(120, 40, seed=3)
    b, _ = E.build(120, 40, seed=3)
    c, _ = E.build(120, 40, seed=4)
    assert data_hash(a) == data_hash(b) != data_hash(c)
    assert not any(guard.leaks(x) for x in a)
    assert stats["total"] == len(a) and sum(stats["world"].values()) + 40 - stats["removed_as_eval_leak"] == len(a)
    # the guard is not blind: a task's own text (its action list aside) or tree is caught
    t1 = E._task_template("t1-navigation")
    assert guard.leaks({"description": "Note. " + t1["zero_shot_task"], "tree": "<root/>"})


def test_a_variant_of_each_world_idiom_passes_its_simulation():
    rng = random.Random(2024)
    exs = [fn(rng) for fn, _ in E.WORLD_FAMILIES.values()]
    stats = E.verify_variants(exs, seeds_per_task=1)
    assert stats == {f: [1, 1] for f in E.WORLD_FAMILIES}, stats
    # and a wrong tree fails: the verification is not a rubber stamp
    bad = E.f_visits(random.Random(1))
    bad.tree = bad.tree.replace("<MoveTo", "<MoveTo", 1)
    lines = bad.tree.splitlines()
    moves = [i for i, ln in enumerate(lines) if "<MoveTo" in ln]
    lines[moves[0]], lines[moves[-1]] = lines[moves[-1]], lines[moves[0]]
    bad.tree = "\n".join(lines)
    assert E.verify_variants([bad], seeds_per_task=1) == {"visits": [0, 1]}


def test_family_weights_and_the_second_phrasing():
    """Weights change the mix toward the named families; phrasing 2 adds the "tasked to" openings and
    bare "explore X" descriptions while phrasing 1 (the default) stays exactly the first engine's."""
    base = E.world_examples(300, seed=5)
    heavy = E.world_examples(300, seed=5, weights={"explore": 20})
    count = lambda xs, f: sum(e.family.split("+")[0] == f for e in xs)  # noqa: E731
    assert count(heavy, "explore") > 3 * max(1, count(base, "explore"))
    v1 = E.world_examples(300, seed=5, phrasing=1)
    assert [e.description for e in v1] == [e.description for e in base]
    v2 = E.world_examples(600, seed=5, phrasing=2)
    assert any("tasked to" in e.description for e in v2) and not any("tasked to" in e.description for e in base)
    bare = [e for e in v2 if e.family == "explore" and "until" not in e.description and "repeat" not in e.description]
    assert bare and all("RetryUntilSuccessful" in e.tree for e in bare)  # no stated end: still explore until done
    # the phrasing switch does not leak into later default builds
    assert [e.description for e in E.world_examples(300, seed=5)] == [e.description for e in base]


def test_a_corrupted_tree_swaps_or_drops_one_child_and_stays_valid():
    rng = random.Random(0)
    ex = next(e for e in E.world_examples(40, 2) if e.family == "visits")
    kinds = set()
    for _ in range(30):
        wrong = E.corrupt(ex.tree, rng)
        assert wrong is not None and wrong != ex.tree
        _, diags = check_text(wrong, palette_from_xml(E.palette_xml(ex.nodes)))
        assert not _errors(diags), wrong
        moves = re.findall(r"<MoveTo [^>]*/>", wrong)
        right = re.findall(r"<MoveTo [^>]*/>", ex.tree)
        kinds.add("drop" if len(moves) == len(right) - 1 else "swap" if sorted(moves) == sorted(right) else "?")
    assert kinds == {"drop", "swap"}
    assert E.corrupt('<root BTCPP_format="4"><BehaviorTree ID="M"><MoveTo x="1" y="2"/></BehaviorTree></root>', rng) is None


def test_repair_pairs_show_the_simulators_verdict_on_a_wrong_tree_and_answer_the_right_one():
    from treewright.gen import prompts as P
    from treewright.gen.train import example_prompt

    wex = [e for e in E.world_examples(60, 4) if e.family in ("visits", "priority")][:8]
    pairs, stats = E.repair_examples(wex, 3, seed=1)
    assert len(pairs) == 3 and stats["kept"] == 3 and stats["tried"] >= 3
    for p in pairs:
        (wrong, follow_up), = p["history"]
        assert wrong != p["tree"] and follow_up.startswith("The behavior tree above has these problems:")
        assert "- in simulation (seed " in follow_up and "Write the whole corrected behavior tree" in follow_up
        assert p["source"].startswith("engine-repair:")
        prompt = example_prompt(p, "plain", None)
        assert wrong.strip() in prompt and follow_up in prompt and prompt.index(wrong.strip()) < prompt.index(follow_up)
        assert p["tree"].strip() not in prompt  # the answer is only the target
    # the verdict is the simulator's own, in the repair loop's words
    assert P.simulation_problems({"seeds": [{"seed": 3, "passed": True}, {"seed": 4, "passed": False, "reason": "x"}]}) \
        == "- in simulation (seed 4): x"
