"""The mix adapter (gen/rowadapter.py): in one batch, the rows it marks compute what the model with the mix
adapter alone computes and the other rows what the model's own adapter computes; one sample never sees it;
generate() draws the last half of its candidates from it and says so; bad adapters are clear errors."""
import pytest
import torch

from treewright.gen import prompts as P
from treewright.gen.api import GenerationRequest, generate
from treewright.gen.backend import MODELS, ModelError, load_model, resolve_model
from treewright.gen.decode import decode_batch
from treewright.gen.grammar import build_grammar
from treewright.gen.train import palette_from_xml
from tiny import build_tiny_model

PAL = palette_from_xml('<root BTCPP_format="4"><TreeNodesModel><Action ID="MoveTo"><input_port name="x" type="int"/>'
                       '<input_port name="y" type="int"/></Action><Condition ID="IsClear"/></TreeNodesModel></root>')
PROMPTS = ["Go to (1, 2) then (3, 4).", "Check it is clear, then move to (5, 6).", "Visit 7 7.", "Move to 2 9 if clear."]
TARGETS = ["q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj"]


def _random_adapter(model_dir, out, seed, r=4, **kw):
    from peft import LoraConfig, get_peft_model
    from transformers import AutoModelForCausalLM

    torch.manual_seed(seed)
    base = AutoModelForCausalLM.from_pretrained(model_dir)
    cfg = LoraConfig(r=r, lora_alpha=2 * r, init_lora_weights=False, task_type="CAUSAL_LM", target_modules=TARGETS, **kw)
    m = get_peft_model(base, cfg)
    with torch.no_grad():  # larger than peft's random init, so the two adapters decode different trees
        for n, p in m.named_parameters():
            if "lora_" in n:
                p.mul_(4.0)
    m.save_pretrained(out)
    return out


@pytest.fixture(scope="module")
def own(tiny_model_dir, tmp_path_factory):
    return _random_adapter(tiny_model_dir, tmp_path_factory.mktemp("own") / "lora", 3)


@pytest.fixture(scope="module")
def mix(tiny_model_dir, tmp_path_factory):
    # another rank than the own adapter's: the difference is stacked, not added rank by rank
    return _random_adapter(tiny_model_dir, tmp_path_factory.mktemp("mix") / "lora", 5, r=6)


def _greedy(lm, desc):
    prompt = P.build_prompt(P.PromptParts(desc, PAL), lm.prompt_style, lm.tokenizer)
    (c,), _ = decode_batch(lm, prompt, k=1, ebnf=build_grammar(PAL), max_new_tokens=40, temperature=0.0, seed=0)
    return c.text


def test_marked_rows_compute_the_mix_adapters_logits_and_the_others_the_own(tiny_model_dir, own, mix):
    lm = load_model(resolve_model(str(tiny_model_dir), adapter=str(own), mix_adapter=str(mix)))
    alone_own = load_model(resolve_model(str(tiny_model_dir), adapter=str(own)))
    alone_mix = load_model(resolve_model(str(tiny_model_dir), adapter=str(mix)))
    assert lm.row_adapter is not None and lm.row_adapter.layers == 2 * len(TARGETS)
    ids = torch.tensor([lm.tokenizer("<s> Go to (1, 2) then (3, 4).")["input_ids"]])
    with torch.no_grad():
        want_own = alone_own.model(input_ids=ids).logits[0]
        want_mix = alone_mix.model(input_ids=ids).logits[0]
        assert (want_own - want_mix).abs().max() > 0.1  # the two adapters differ, so the test means something
        lm.row_adapter.rows([False, True, False])
        got = lm.model(input_ids=ids.repeat(3, 1)).logits
        lm.row_adapter.rows(None)
        plain = lm.model(input_ids=ids).logits[0]
    torch.testing.assert_close(got[0], want_own, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(got[2], want_own, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(got[1], want_mix, atol=1e-4, rtol=1e-4)
    # no row marked: the hooks are off, the model is its own adapter's bit for bit
    assert not any(m._forward_hooks for m in lm.model.modules())
    assert torch.equal(plain, want_own)


def test_a_mixed_batch_decodes_each_adapters_greedy_tree_and_one_sample_only_the_own(tiny_model_dir, own, mix):
    lm = load_model(resolve_model(str(tiny_model_dir), adapter=str(own), mix_adapter=str(mix)))
    alone_own = load_model(resolve_model(str(tiny_model_dir), adapter=str(own)))
    alone_mix = load_model(resolve_model(str(tiny_model_dir), adapter=str(mix)))
    differ = 0
    for desc in PROMPTS:
        prompt = P.build_prompt(P.PromptParts(desc, PAL), lm.prompt_style, lm.tokenizer)
        outs, _ = decode_batch(lm, prompt, k=4, ebnf=build_grammar(PAL), max_new_tokens=40, temperature=1.0, seed=0,
                               mix_rows=[False, False, True, True])
        a, b = _greedy(alone_own, desc), _greedy(alone_mix, desc)
        differ += a != b
        assert outs[0].text == a and outs[0].greedy and not outs[0].mix, desc
        assert outs[2].text == b and outs[2].greedy and outs[2].mix, desc
        assert not outs[1].greedy and not outs[3].greedy and outs[3].mix and not outs[1].mix
        assert _greedy(lm, desc) == a  # one row: the own adapter alone
    assert differ >= 1


def test_generate_takes_half_its_candidates_from_the_mix_and_one_sample_from_the_own(tiny_model_dir, own, mix):
    req = dict(description="Move to (1, 2), then to (3, 4).", palette=PAL, model=str(tiny_model_dir), adapter=str(own),
               mix_adapter=str(mix), repair=0, rounds=1, max_new_tokens=40,
               draft=False)  # the decoded rows only (the draft: test_gen)
    res = generate(GenerationRequest(samples=4, **req))
    assert [a.mix for a in res.attempts] == [False, False, True, True]
    assert res.model["mix_adapter"] == str(mix)
    won = res.attempts[res.selection["candidate"]]
    assert ("from the mix adapter" in res.selection["reason"]) == won.mix
    one = generate(GenerationRequest(samples=1, **req))
    assert [a.mix for a in one.attempts] == [False]
    alone = generate(GenerationRequest(samples=1, **dict(req, mix_adapter="none")))
    assert one.attempts[0].raw == alone.attempts[0].raw


def test_bf16_packed_rows_follow_the_mix_adapter_too(tiny_model_dir, own, mix, monkeypatch):
    lm = load_model(resolve_model(str(tiny_model_dir), adapter=str(own), mix_adapter=str(mix)), quantize="bf16")
    alone_mix = load_model(resolve_model(str(tiny_model_dir), adapter=str(mix)), quantize="bf16")
    alone_own = load_model(resolve_model(str(tiny_model_dir), adapter=str(own)), quantize="bf16")
    ids = torch.tensor([lm.tokenizer("<s> Visit 7 7.")["input_ids"]])
    with torch.no_grad():
        lm.row_adapter.rows([False, True, True, True])
        got = lm.model(input_ids=ids.repeat(4, 1)).logits.float()
        lm.row_adapter.rows(None)
        want_mix = alone_mix.model(input_ids=ids).logits[0].float()
        want_own = alone_own.model(input_ids=ids).logits[0].float()
    gap = (want_own - want_mix).abs().max()
    assert gap > 0.1
    assert (got[1] - want_mix).abs().max() < gap / 4  # bf16 rounding, far below the adapters' difference
    assert (got[0] - want_own).abs().max() < gap / 4


def test_the_embedded_config_names_its_mix_and_an_adapter_or_none_drops_it(own):
    spec = resolve_model("embedded")
    assert spec.mix_adapter == MODELS / "embedded-mix-adapter"
    assert (spec.mix_adapter / "adapter_config.json").is_file()
    assert resolve_model("embedded", adapter=str(own)).mix_adapter is None
    assert resolve_model("embedded", mix_adapter="none").mix_adapter is None
    both = resolve_model("embedded", adapter=str(own), mix_adapter=str(spec.mix_adapter))
    assert both.adapter == own and both.mix_adapter == spec.mix_adapter


def test_bad_mix_adapters_are_clear_errors(tiny_model_dir, own, tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(ModelError, match="mix adapter .* has no adapter_config.json"):
        resolve_model(str(tiny_model_dir), adapter=str(own), mix_adapter=str(tmp_path / "empty"))
    dora = _random_adapter(tiny_model_dir, tmp_path / "dora", 7, use_dora=True)
    with pytest.raises(ModelError, match="only plain LoRA"):
        load_model(resolve_model(str(tiny_model_dir), adapter=str(own), mix_adapter=str(dora)))
    other = build_tiny_model(tmp_path / "deeper", layers=3)
    foreign = _random_adapter(other, tmp_path / "foreign", 8)
    with pytest.raises(ModelError, match="has no layer model.layers.2"):
        load_model(resolve_model(str(tiny_model_dir), adapter=str(own), mix_adapter=str(foreign)))
