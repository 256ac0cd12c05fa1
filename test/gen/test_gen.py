"""Generation: loading, prompts, grammar-constrained decoding, repair, cancellation,
adapters and training, all on a tiny model built offline (no hub)."""
import json
import threading

import pytest

from treewright import MODELS, ROOT
from treewright.bt.palette import Palette
from treewright.cancel import Cancelled
from treewright.check import check_text
from treewright.gen import prompts as P
from treewright.gen.api import GenerationError, GenerationRequest, actions_named_in, extract_tree, generate
from treewright.gen.backend import ModelError, get_model, resolve_model
from treewright.gen.grammar import GrammarOptions, build_grammar

EVAL_PROMPTS = MODELS / "data" / "btgenbot" / "derived" / "eval_task_prompts.json"
TYPED_PALETTE = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="Pick"><input_port name="item" type="std::string"/><input_port name="force" type="double" default="1.0"/>
    <output_port name="pose" type="Pose"/></Action>
  <Action ID="Wave"><input_port name="times" type="int" required="true"/><input_port name="loud" type="bool"/></Action>
  <Condition ID="IsClear"/>
</TreeNodesModel></root>"""
SMALL = GrammarOptions(max_depth=3, max_children=2, max_value_chars=6, max_ws=2)


def _errors(diags):
    return [d for d in diags if int(d.severity) == 1]


@pytest.fixture
def typed_palette(tmp_path):
    f = tmp_path / "typed.xml"
    f.write_text(TYPED_PALETTE)
    return f


# --- prompts -------------------------------------------------------------------------------------

def test_paper_templates_byte_for_byte():
    """The paper's prompts rebuilt from the templates equal the PDF text exactly
    (the PDF prints the Llama-2 newlines as the two characters backslash-n)."""
    data = json.loads(EVAL_PROMPTS.read_text())
    assert P.SYSTEM_ZERO_SHOT == data["system_prompt_zero_shot"]
    assert P.SYSTEM_ONE_SHOT == data["system_prompt_one_shot_and_training"]
    assert P.LLAMA2_ZERO_SHOT.replace("\n", "\\n") == data["template_zero_shot"]
    assert P.LLAMA2_ONE_SHOT.replace("\n", "\\n") == data["template_one_shot"]
    assert len(data["tasks"]) == 9
    for t in data["tasks"]:
        assert P.llama2_zero_shot(t["zero_shot_task"], literal_newlines=True) == t["zero_shot_prompt"]
        pdf = t["one_shot_prompt_codellama_pdf"]
        # the PDF renders the example tree on one line: take that rendering as the example
        ex_bt = pdf.split(" [/INST] ", 1)[1].split(" </s><s>[INST] ")[0]
        got = P.llama2_one_shot(t["one_shot_task"], t["one_shot_example_description"], ex_bt, literal_newlines=True)
        assert got == pdf
    # the real prompt has real newlines and no backslash
    z = P.llama2_zero_shot("Go.")
    assert z == "<s>[INST] <<SYS>>\n" + P.SYSTEM_ZERO_SHOT + "\n<</SYS>>\n\nGo. [/INST]"


def test_llama2_prompt_for_a_task_text_is_the_papers():
    data = json.loads(EVAL_PROMPTS.read_text())
    t = data["tasks"][2]
    pal = Palette.from_files([ROOT / "tasks" / "t3-fallback-navigation" / "palette.xml"])
    parts = P.PromptParts(t["zero_shot_task"], pal)
    # the task text already names its actions: nothing is appended, the paper's prompt results
    assert P.build_prompt(parts, "llama2").replace("\n", "\\n") == t["zero_shot_prompt"]
    # a description that does not name them gets the paper's sentence
    s = P.build_prompt(P.PromptParts("Visit (1,2).", pal), "llama2")
    assert s.endswith('Visit (1,2). The available actions are: "MoveTo", "CheckReachable", "Continue" [/INST]')


def test_chat_prompt_renders_palette_ports(tiny_model_dir, typed_palette):
    lm = get_model(str(tiny_model_dir))
    pal = Palette.from_files([typed_palette])
    s = P.build_prompt(P.PromptParts("Pick the cup.", pal), "chat", lm.tokenizer)
    assert "Action Pick(item: std::string, force: double, pose out: Pose)" in s
    assert "Action Wave(times: int, loud: bool)" in s and "Condition IsClear()" in s
    assert s.startswith("<s>[INST] " + P.SYSTEM_ZERO_SHOT)


def test_actions_named_in_description():
    assert actions_named_in('Do it. The available actions are: "moveTo", "Pick"') == ["moveTo", "Pick"]
    assert actions_named_in("no list here") == []


# --- loading ------------------------------------------------------------------------------------

def test_resolve_errors_are_clear(tmp_path):
    with pytest.raises(ModelError, match="neither a model config"):
        resolve_model(str(tmp_path / "nope"))
    with pytest.raises(ModelError, match="does not exist"):
        resolve_model("btgenbot-llamachat-7b")  # configs exist; the weights are the user's download
    assert resolve_model("embedded", adapter="none").kind == "embedded-gguf"


def test_real_loading_path_and_model_cache(tiny_model_dir):
    lm = get_model(str(tiny_model_dir))
    assert lm.device == "cpu" and lm.dtype == "float32"
    assert lm.prompt_style == "chat"  # the tokenizer has a chat template
    assert get_model(str(tiny_model_dir)) is lm  # loaded once, kept


# --- constrained decoding -------------------------------------------------------------------------

@pytest.mark.parametrize("palette_file", ["typed", "t9-multi-station-assembly"])
def test_constrained_random_model_gives_only_valid_palette_trees(tiny_model_dir, typed_palette, palette_file):
    """A random-init model, sampled at temperature 1 over many seeds, under the grammar:
    every output parses, uses only palette/built-in nodes and their ports, and has no error."""
    f = typed_palette if palette_file == "typed" else ROOT / "tasks" / palette_file / "palette.xml"
    pal = Palette.from_files([f])
    allowed = set(pal.nodes)
    seen_nodes = set()
    for seed in range(8):
        req = GenerationRequest(description="Do the task.", palette=pal, model=str(tiny_model_dir), seed=seed,
                                temperature=1.0, repair=0, max_new_tokens=700, grammar=SMALL)
        res = generate(req)
        assert res.attempts[0].stop == "eos", res.text
        doc, diags = check_text(res.text, pal)
        assert doc.root is not None and not _errors(diags), (res.text, [d.message for d in _errors(diags)])
        assert res.ok and res.attempts[0].fixes == []
        for el in doc.trees["MainTree"].iter():
            if el.tag != "BehaviorTree":
                assert el.tag in allowed
                seen_nodes.add(el.tag)
                model = pal.nodes[el.tag]
                assert set(el.attrib) <= set(model.ports) | {"name"}
                assert all(p in el.attrib for p, pm in model.ports.items() if pm.required)
    assert len(seen_nodes) >= 4  # the grammar really offers the palette, not one fixed tree


def test_grammar_rejects_unknown_nodes(typed_palette):
    import xgrammar as xgr
    from transformers import AutoTokenizer  # noqa: F401

    ebnf = build_grammar(Palette.from_files([typed_palette]), SMALL)
    g = xgr.Grammar.from_ebnf(ebnf)
    assert "Pick" in ebnf and "FlyTo" not in ebnf
    with pytest.raises(ValueError, match="no action"):
        build_grammar(Palette("4", []), SMALL.__class__(include_builtin_leaves=False))
    assert g is not None


def test_unconstrained_random_model_goes_through_the_repair_loop(tiny_model_dir, typed_palette):
    pal = Palette.from_files([typed_palette])
    req = GenerationRequest(description="Pick the cup.", palette=pal, model=str(tiny_model_dir),
                            constrain=False, repair=2, max_new_tokens=24, samples=1)
    res = generate(req)
    assert not res.ok and len(res.attempts) == 3  # 1 try + 2 repairs, each with errors
    assert all(a.errors > 0 for a in res.attempts)
    d = res.to_dict()
    assert d["model"]["constrained"] is False and d["tokens"]["generated"] > 0 and d["diagnostics"]


def test_repair_prompt_carries_the_diagnostics(tiny_model_dir, typed_palette):
    lm = get_model(str(tiny_model_dir))
    pal = Palette.from_files([typed_palette])
    bad = '<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence><FlyTo/></Sequence></BehaviorTree></root>'
    _, diags = check_text(bad, pal)
    probs = P.format_problems(_errors(diags))
    assert "FlyTo" in probs
    parts = P.PromptParts("Pick the cup.", pal, history=[(bad, P.REPAIR_REQUEST.format(problems=probs))])
    s = P.build_prompt(parts, "llama2")
    assert s.endswith(" " + bad + " </s><s>[INST] " + P.REPAIR_REQUEST.format(problems=probs) + " [/INST]")
    c = P.build_prompt(parts, "chat", lm.tokenizer)
    assert bad in c and "FlyTo" in c.split(bad, 1)[1]


def test_extract_tree():
    assert extract_tree("Sure!\n```xml\n<root><BehaviorTree/></root>\n```") == "<root><BehaviorTree/></root>"
    assert extract_tree("x <BehaviorTree><A/></BehaviorTree> y").startswith('<root BTCPP_format="4">\n<BehaviorTree>')


# --- requests and cancellation ---------------------------------------------------------------------

def test_bad_requests_get_clear_errors(tiny_model_dir, tmp_path):
    with pytest.raises(GenerationError, match="no actions"):
        generate(GenerationRequest(description="Do something.", model=str(tiny_model_dir)))
    with pytest.raises(GenerationError, match="unknown task"):
        generate(GenerationRequest(task_id="no-such-task", model=str(tiny_model_dir)))
    bad = tmp_path / "bad.xml"
    bad.write_text("<root><TreeNodesModel>")
    with pytest.raises(GenerationError, match="bad.xml"):
        generate(GenerationRequest(description="x", palette_files=[str(bad)], model=str(tiny_model_dir)))


def test_actions_option_declares_nodes(tiny_model_dir):
    res = generate(GenerationRequest(description="Wave twice.", actions=["wave", "Beep"], model=str(tiny_model_dir),
                                     temperature=1.0, seed=3, grammar=SMALL, max_new_tokens=700))
    assert res.palette_nodes == ["Wave", "Beep"] and res.ok
    assert 'The available actions' not in res.prompt and "Action Wave()" in res.prompt


def test_cancel_before_and_during(tiny_model_dir, typed_palette):
    pal = Palette.from_files([typed_palette])
    ev = threading.Event()
    ev.set()
    with pytest.raises(Cancelled):
        generate(GenerationRequest(description="x", palette=pal, model=str(tiny_model_dir)), cancel=ev)
    ev2 = threading.Event()
    seen = []

    def progress(msg, frac=None):
        seen.append(msg)
        if msg.startswith("generating:"):
            ev2.set()  # the user presses cancel while tokens stream

    with pytest.raises(Cancelled):
        generate(GenerationRequest(description="x", palette=pal, model=str(tiny_model_dir), constrain=False,
                                   max_new_tokens=400), progress=progress, cancel=ev2)
    assert any(m.startswith("generating:") for m in seen)


def test_time_budget_returns_best_so_far(tiny_model_dir, typed_palette):
    pal = Palette.from_files([typed_palette])
    res = generate(GenerationRequest(description="x", palette=pal, model=str(tiny_model_dir), constrain=False,
                                     max_new_tokens=100000, repair=5, time_budget_s=0.5, samples=1))
    assert res.attempts and res.attempts[-1].stop == "time" and len(res.attempts) <= 2
    assert not res.ok


def test_samples_are_simulated_on_a_task(tiny_model_dir):
    """With a task and several samples, each valid tree goes to the simulator; a
    random model's trees fail the task, so every sample is drawn and none is ok."""
    res = generate(GenerationRequest(task_id="t1-navigation", model=str(tiny_model_dir), samples=2, sim_seeds=[1], shots=1,
                                     temperature=1.0, seed=5, grammar=SMALL, max_new_tokens=700, repair=1, rounds=1,
                                     draft=False))
    sims = [a.simulation for a in res.attempts if a.simulation is not None]
    # two candidates in one batch, both simulated and failing; then one repair prompted with the
    # simulation's verdict, simulated too
    assert [(a.sample, a.repair) for a in res.attempts] == [(0, 0), (1, 0), (0, 1)]
    assert len(sims) == 3 and all(a.errors == 0 for a in res.attempts)
    assert all(s["task"] == "t1-navigation" and s["passed"] is False for s in sims)
    assert res.selection["of"] == 2 and "simulation passed 0/1 seeds" in res.selection["reason"]
    assert not res.ok and res.simulation is not None and res.to_dict()["simulation"]["passed"] is False
    assert "visit a sequence of locations" in res.prompt and '<MoveTo x="7" y="1"/>' in res.prompt  # one-shot


def test_more_rounds_only_where_the_simulator_judges(tiny_model_dir, typed_palette):
    """Without a task one batch is decoded whatever --rounds says (coverage alone picked hot trees that fit
    the counts, not the job); with a task and nothing passing, every round runs (test_repair)."""
    pal = Palette.from_files([typed_palette])
    res = generate(GenerationRequest(description="Go to (1, 2) then (3, 4).", palette=pal, model=str(tiny_model_dir),
                                     samples=2, rounds=3, temperature=1.0, seed=1, grammar=SMALL, max_new_tokens=120,
                                     repair=0))
    assert res.selection["rounds"] == 1 and res.selection["of"] == 2 and len(res.attempts) == 2


DRAFT_PALETTE = """<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="DriveTo"><input_port name="x" type="double"/><input_port name="y" type="double"/></Action>
  <Action ID="TakeSample"><input_port name="depth_cm" type="int"/></Action>
  <Action ID="ReturnToLander"/>
</TreeNodesModel></root>"""
DRAFT_DESCRIPTION = ("Drive to (2, 1), then to (7.5, -4). At each point, take a sample 30 cm deep, trying up to 2 times. "
                     'In case of failure, return to the lander. Use "DriveTo", "TakeSample" and "ReturnToLander".')


def test_the_search_ranks_the_rule_based_draft_and_says_when_it_won(tiny_model_dir, tmp_path):
    """A random model's trees cover little of the description; the draft covers it all, so it wins and the
    selection says so. --no-draft ranks only decoded trees, and one sample never has a draft."""
    from treewright.gen.draft import draft

    f = tmp_path / "rover.xml"
    f.write_text(DRAFT_PALETTE)
    pal = Palette.from_files([f])
    req = dict(description=DRAFT_DESCRIPTION, palette=pal, model=str(tiny_model_dir), grammar=SMALL,
               max_new_tokens=60, repair=0, seed=3)
    res = generate(GenerationRequest(samples=2, **req))
    won = res.attempts[res.selection["candidate"]]
    assert won.draft and won.stop == "draft" and "rule-based draft" in res.selection["reason"]
    assert res.ok and res.text == draft(DRAFT_DESCRIPTION, pal) and res.selection["coverage"]["actions_missing"] == []
    assert [a.draft for a in res.attempts] == [False, False, True] and res.selection["of"] == 2
    off = generate(GenerationRequest(samples=2, draft=False, **req))
    assert not any(a.draft for a in off.attempts) and "draft" not in off.selection["reason"]
    one = generate(GenerationRequest(samples=1, **req))
    assert len(one.attempts) == 1 and not one.attempts[0].draft


def test_a_draft_that_raises_leaves_the_search_to_the_decoded_trees(tiny_model_dir, tmp_path, monkeypatch, caplog):
    """The draft is one optional candidate: an error in it is logged and the decoded trees are ranked alone."""
    import treewright.gen.api as api

    def broken(description, palette):
        raise IndexError("a bug in the draft")
    monkeypatch.setattr(api, "draft_tree", broken)
    f = tmp_path / "rover.xml"
    f.write_text(DRAFT_PALETTE)
    res = generate(GenerationRequest(description=DRAFT_DESCRIPTION, palette=Palette.from_files([f]), model=str(tiny_model_dir),
                                     grammar=SMALL, max_new_tokens=60, repair=0, seed=3, samples=2))
    assert res.text and len(res.attempts) == 2 and not any(a.draft for a in res.attempts)
    assert "rule-based draft failed" in caplog.text


def test_on_a_task_the_draft_is_simulated_like_the_decoded_trees(tiny_model_dir):
    """t1's description is a list of points: the draft visits them in order, the simulator passes it, and it
    is returned; the random model's trees fail."""
    res = generate(GenerationRequest(task_id="t1-navigation", model=str(tiny_model_dir), samples=2, sim_seeds=[1],
                                     temperature=1.0, seed=5, grammar=SMALL, max_new_tokens=200, repair=0, rounds=1))
    won = res.attempts[res.selection["candidate"]]
    assert won.draft and won.simulation["passed"] and res.ok
    assert "simulation passed 1/1 seeds" in res.selection["reason"] and "rule-based draft" in res.selection["reason"]


def test_on_a_coverage_tie_the_draft_ranks_first_and_a_better_decoded_tree_still_wins(tmp_path):
    from treewright.gen import api
    from treewright.gen.draft import draft

    f = tmp_path / "rover.xml"
    f.write_text(DRAFT_PALETTE)
    pal = Palette.from_files([f])
    text = draft(DRAFT_DESCRIPTION, pal)
    # the same names, values and cue tags in the wrong places: coverage ties with the draft
    wrong = ('<root BTCPP_format="4" main_tree_to_execute="MainTree"><BehaviorTree ID="MainTree"><Fallback>'
             '<RetryUntilSuccessful num_attempts="2"><Sequence><TakeSample depth_cm="30"/><DriveTo x="2" y="1"/>'
             '<DriveTo x="7.5" y="-4"/></Sequence></RetryUntilSuccessful><ReturnToLander/></Fallback></BehaviorTree></root>')
    decoded = api._candidate(0, wrong, "eos", DRAFT_DESCRIPTION, pal)
    decoded.attempt = api.Attempt(0, 0, 0, 0, 0.0, wrong, decoded.text, 0, [], "eos")
    d = api._draft_candidate(1, DRAFT_DESCRIPTION, pal, {})
    assert d.text == text and decoded.coverage.score == d.coverage.score == 1.0
    assert sorted([decoded, d], key=lambda c: c.key())[0] is d
    # a draft that covers less loses to a decoded tree that covers more
    d_less = api._draft_candidate(1, DRAFT_DESCRIPTION.replace("trying up to 2 times. ", ""), pal, {})
    d_less.coverage = api.coverage(DRAFT_DESCRIPTION, pal, d_less.text)
    assert d_less.coverage.score < 1.0 and sorted([d_less, decoded], key=lambda c: c.key())[0] is decoded
