"""Decoding speed levers that must not change what is generated: the adapter merged into the weights
(same tokens as peft's unmerged layers at temperature 0), int8 decoder weights (still inside the
grammar), the token steps' thread count under load, and clear errors for bad settings."""
import subprocess
import sys
import time

import pytest
import torch

from treewright.gen import prompts as P
from treewright.gen.backend import FP32_ATTENTION, ModelError, _sdpa_fp32, get_model, load_model, resolve_model
from treewright.gen.decode import decode_batch, runnable_now, step_threads
from treewright.gen.grammar import build_grammar
from treewright.gen.train import palette_from_xml

PAL = palette_from_xml('<root BTCPP_format="4"><TreeNodesModel><Action ID="MoveTo"><input_port name="x" type="int"/>'
                       '<input_port name="y" type="int"/></Action><Condition ID="IsClear"/></TreeNodesModel></root>')
PROMPTS = ["Go to (1, 2) then (3, 4).", "Check it is clear, then move to (5, 6).", "Visit 7 7."]


@pytest.fixture(scope="module")
def random_adapter(tiny_model_dir, tmp_path_factory):
    """A LoRA adapter with random (not no-op) weights on every projection of the tiny model."""
    from peft import LoraConfig, get_peft_model
    from transformers import AutoModelForCausalLM

    torch.manual_seed(3)
    base = AutoModelForCausalLM.from_pretrained(tiny_model_dir)
    cfg = LoraConfig(r=4, lora_alpha=8, init_lora_weights=False, task_type="CAUSAL_LM",
                     target_modules=["q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj"])
    m = get_peft_model(base, cfg)
    out = tmp_path_factory.mktemp("adapter") / "lora"
    m.save_pretrained(out)
    return out


def _decode(lm, desc, k=1):
    prompt = P.build_prompt(P.PromptParts(desc, PAL), lm.prompt_style, lm.tokenizer)
    outs, _ = decode_batch(lm, prompt, k=k, ebnf=build_grammar(PAL), max_new_tokens=48, temperature=0.0 if k == 1 else 1.0,
                           seed=0)
    return outs


def test_the_merged_adapter_decodes_the_same_tokens_as_peft(tiny_model_dir, random_adapter):
    spec = resolve_model(str(tiny_model_dir), adapter=str(random_adapter))
    ref = load_model(spec, merge=False)
    fast = load_model(spec)
    assert type(ref.model).__name__.startswith("Peft") and not type(fast.model).__name__.startswith("Peft")
    plain = load_model(resolve_model(str(tiny_model_dir), adapter="none"))
    seen_effect = False
    for desc in PROMPTS:
        a, b = _decode(ref, desc)[0], _decode(fast, desc)[0]
        assert a.text == b.text and a.new_tokens == b.new_tokens > 0, desc
        seen_effect |= _decode(plain, desc)[0].text != a.text
        # a batch's greedy row is the same tree too
        assert _decode(fast, desc, k=3)[0].text == a.text
    assert seen_effect  # the adapter is not a no-op, so the comparison means something


def test_int8_weights_quantize_the_decoder_and_stay_inside_the_grammar(tiny_model_dir, random_adapter):
    from treewright.check import check_text

    lm = load_model(resolve_model(str(tiny_model_dir), adapter=str(random_adapter)), quantize="int8")
    kinds = {type(m).__module__ for m in lm.model.model.modules()}
    assert any("quantized" in k for k in kinds)
    assert type(lm.model.get_output_embeddings()).__name__ == "Linear"  # the head stays full precision
    for desc in PROMPTS:
        out = _decode(lm, desc)[0]
        if out.stop == "eos":  # a finished tree under the grammar parses and uses only the palette's nodes
            _, diags = check_text(out.text, PAL)
            assert not [d for d in diags if d.code in ("BT001", "BT030", "BT100")], out.text


def test_bf16_weights_decode_inside_the_grammar(tiny_model_dir, random_adapter):
    from treewright.check import check_text

    spec = resolve_model(str(tiny_model_dir), adapter=str(random_adapter))
    lm = load_model(spec, quantize="bf16")
    assert lm.dtype == "bfloat16" and lm.quantize == "bf16"
    assert {p.dtype for p in lm.model.parameters()} == {torch.bfloat16}  # head and embeddings included
    assert lm.model.config._attn_implementation == FP32_ATTENTION  # torch's bf16 SDPA is ~10x slower on CPU
    ref = load_model(spec)
    finished = 0
    for desc in PROMPTS:
        out = _decode(lm, desc)[0]
        assert out.new_tokens > 0
        if out.stop == "eos":
            finished += 1
            _, diags = check_text(out.text, PAL)
            assert not [d for d in diags if d.code in ("BT001", "BT030", "BT100")], out.text
        # a batch's greedy row is the single greedy decode, in bf16 too
        assert _decode(lm, desc, k=3)[0].text == out.text
    assert _decode(ref, PROMPTS[0])[0].new_tokens > 0


def test_bf16_linears_are_prepacked_and_decode_what_the_plain_layers_decode(tiny_model_dir, random_adapter, monkeypatch):
    """The default bf16 load swaps the decoder's linear layers for oneDNN-prepacked ones (gen/packed.py: K rows
    cost about one); the head stays; the logits are the plain layers' (within bf16 rounding) and the greedy
    trees the same; TREEWRIGHT_PACKED_LINEAR=0 keeps the plain layers."""
    from treewright.gen.packed import available, pack_linears, packed_linear_class

    assert available()  # this torch has oneDNN: the lever is exercised, not skipped
    spec = resolve_model(str(tiny_model_dir), adapter=str(random_adapter))
    lm = load_model(spec, quantize="bf16")
    monkeypatch.setenv("TREEWRIGHT_PACKED_LINEAR", "0")
    plain = load_model(spec, quantize="bf16")
    Packed = packed_linear_class()
    n_layers = lm.model.config.num_hidden_layers
    assert sum(isinstance(m, Packed) for m in lm.model.model.modules()) == 7 * n_layers  # q k v o gate up down
    assert not any(isinstance(m, Packed) for m in plain.model.modules())
    assert type(lm.model.get_output_embeddings()) is torch.nn.Linear
    ids = torch.tensor([lm.tokenizer("Go to (1, 2) then (3, 4).")["input_ids"]])
    with torch.no_grad():
        a, b = lm.model(input_ids=ids).logits.float(), plain.model(input_ids=ids).logits.float()
        a4, b4 = (m.model(input_ids=ids.repeat(4, 1)).logits.float() for m in (lm, plain))
    assert torch.allclose(a, b, atol=0.05, rtol=0.02) and torch.allclose(a4, b4, atol=0.05, rtol=0.02)
    for desc in PROMPTS:
        assert _decode(lm, desc)[0].text == _decode(plain, desc)[0].text
        assert _decode(lm, desc, k=4)[0].text == _decode(plain, desc)[0].text
    monkeypatch.delenv("TREEWRIGHT_PACKED_LINEAR")
    fp = load_model(spec)
    assert pack_linears(fp.model) == 0  # float32 layers stay plain (the packing is for bf16)


def _same_weights(a, b):
    sa, sb = a.state_dict(), b.state_dict()
    assert sa.keys() == sb.keys()
    for k in sa:
        assert sa[k].dtype == sb[k].dtype and torch.equal(sa[k], sb[k]), k
    ba, bb = dict(a.named_buffers()), dict(b.named_buffers())
    assert ba.keys() == bb.keys() and all(ba[k].dtype == bb[k].dtype and torch.equal(ba[k], bb[k]) for k in ba)


@pytest.mark.parametrize("dora", [False, True])
def test_bf16_without_the_fp32_model_equals_merge_then_cast(tiny_model_dir, random_adapter, tmp_path, monkeypatch, dora):
    """The low-memory bf16 load (weights mapped from a bf16 copy, the adapter merged against the fp32 originals
    one weight at a time) gives the plain path's weights bit for bit; an adapter it does not handle (DoRA) takes
    the plain path."""
    from treewright.gen import backend

    monkeypatch.setenv("TREEWRIGHT_PACKED_LINEAR", "0")  # weights compared as weights (packed ones are opaque)
    adapter = random_adapter
    if dora:
        from peft import LoraConfig, get_peft_model
        from transformers import AutoModelForCausalLM

        torch.manual_seed(4)
        m = get_peft_model(AutoModelForCausalLM.from_pretrained(tiny_model_dir),
                           LoraConfig(r=4, lora_alpha=8, init_lora_weights=False, use_dora=True, task_type="CAUSAL_LM",
                                      target_modules=["q_proj", "v_proj"]))
        adapter = tmp_path / "dora"
        m.save_pretrained(adapter)
    spec = resolve_model(str(tiny_model_dir), adapter=str(adapter))
    used = []
    real = backend._load_bf16_low_memory
    monkeypatch.setattr(backend, "_load_bf16_low_memory", lambda *a: used.append(real(*a)) or used[-1])
    low = load_model(spec, quantize="bf16")
    assert (used[0] is None) == dora
    assert (backend.bf16_copy_dir(tiny_model_dir) / "treewright-bf16.json").is_file()
    monkeypatch.setattr(backend, "_load_bf16_low_memory", lambda *a: None)
    plain = load_model(spec, quantize="bf16")
    _same_weights(low.model, plain.model)
    assert {p.dtype for p in low.model.parameters()} == {torch.bfloat16}
    assert not type(low.model).__name__.startswith("Peft")
    for desc in PROMPTS[:2]:
        assert _decode(low, desc)[0].text == _decode(plain, desc)[0].text


def test_bf16_attention_runs_in_float32_and_returns_bf16():
    from types import SimpleNamespace

    from transformers.integrations.sdpa_attention import sdpa_attention_forward

    torch.manual_seed(0)
    mod = SimpleNamespace(is_causal=True, num_key_value_groups=4, training=False)
    q = torch.randn(2, 4, 1, 16, dtype=torch.bfloat16)
    k, v = (torch.randn(2, 1, 9, 16, dtype=torch.bfloat16) for _ in range(2))
    mask = torch.zeros(2, 1, 1, 9, dtype=torch.bfloat16)
    mask[1, ..., :3] = float("-inf")  # a padded row
    out, _ = _sdpa_fp32(mod, q, k, v, mask, dropout=0.0, scaling=0.25)
    ref, _ = sdpa_attention_forward(mod, q.float(), k.float(), v.float(), mask.float(), dropout=0.0, scaling=0.25)
    assert out.dtype == torch.bfloat16 and torch.equal(out, ref.to(torch.bfloat16))
    bf, _ = sdpa_attention_forward(mod, q, k, v, mask, dropout=0.0, scaling=0.25)
    assert (out.float() - bf.float()).abs().max() < 0.05  # the same attention, up to bf16 rounding
    o32, _ = _sdpa_fp32(mod, q.float(), k.float(), v.float(), None, dropout=0.0, scaling=0.25)
    assert o32.dtype == torch.float32  # float32 models are left alone


def test_gemma_norms_with_a_precomputed_scale_give_the_same_bits():
    from transformers.models.gemma3.modeling_gemma3 import Gemma3RMSNorm

    from treewright.gen.backend import cache_norm_scales

    torch.manual_seed(1)
    model = torch.nn.Sequential(Gemma3RMSNorm(64), torch.nn.Linear(64, 64))
    with torch.no_grad():
        model[0].weight.normal_()
    for dt in (torch.bfloat16, torch.float32):
        m = model.to(dt)
        x = torch.randn(3, 5, 64, dtype=dt)
        ref = m[0](x)
        fresh = torch.nn.Sequential(Gemma3RMSNorm(64), torch.nn.Linear(64, 64)).to(dt)
        fresh.load_state_dict(m.state_dict())
        assert cache_norm_scales(fresh) == 1  # the Linear is left alone
        out = fresh[0](x)
        assert out.dtype == dt and torch.equal(out, ref)


def test_the_default_is_bf16_only_where_the_cpu_computes_it_natively(monkeypatch):
    from treewright.gen import backend

    assert isinstance(backend.cpu_has_native_bf16(), bool)
    monkeypatch.delenv("TREEWRIGHT_QUANTIZE", raising=False)
    for native, want in ((True, "bf16"), (False, "fp")):
        monkeypatch.setattr(backend, "cpu_has_native_bf16", lambda native=native: native)
        assert backend.default_quantize("cpu") == want
    monkeypatch.setattr(backend, "cpu_has_native_bf16", lambda: True)
    monkeypatch.setenv("TREEWRIGHT_QUANTIZE", "fp")
    assert backend.default_quantize("cpu") == "fp"  # the environment overrides the CPU's answer
    monkeypatch.setenv("TREEWRIGHT_QUANTIZE", "auto")
    assert backend.default_quantize("cpu") == "bf16"
    monkeypatch.setenv("TREEWRIGHT_QUANTIZE", "bf16")
    assert backend.default_quantize("cpu") == "bf16"


def test_bad_quantize_settings_are_clear_errors(tiny_model_dir, monkeypatch):
    monkeypatch.setenv("TREEWRIGHT_QUANTIZE", "int4")
    with pytest.raises(ModelError, match="TREEWRIGHT_QUANTIZE='int4': use one of fp, bf16, int8, auto"):
        get_model(str(tiny_model_dir))
    with pytest.raises(ModelError, match="use one of fp, bf16, int8"):
        load_model(resolve_model(str(tiny_model_dir)), quantize="fp16")


def test_token_steps_use_one_thread_on_a_busy_machine_and_restore_the_setting(tiny_model_dir, monkeypatch):
    assert step_threads(cores=2, load=0.3, runnable=0) is None  # quiet: torch's setting
    assert step_threads(cores=2, load=0.3, runnable=1) == 1  # one busy process beside: a core left to it
    assert step_threads(cores=16, load=0.3, runnable=4) == 12
    assert step_threads(cores=2, load=9.0, runnable=5) == 1
    assert step_threads(cores=1, load=9.0, runnable=9) is None
    assert step_threads(cores=2, load=3.5, runnable=0) is None  # the instant reading wins over the lagging average
    assert step_threads(cores=2, load=0.0, runnable=0) is None
    assert runnable_now() is not None  # readable here (Linux)
    burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        time.sleep(0.5)
        assert runnable_now() >= 2  # the two burners, this instant (the load average would take a minute)
        assert step_threads(cores=2) == 1
    finally:
        for b in burners:
            b.kill()
    monkeypatch.setenv("TREEWRIGHT_DECODE_THREADS", "3")
    assert step_threads(cores=2, load=0.0) == 3
    monkeypatch.setenv("TREEWRIGHT_DECODE_THREADS", "1")
    before = torch.get_num_threads()
    lm = load_model(resolve_model(str(tiny_model_dir)))
    assert _decode(lm, PROMPTS[0])[0].new_tokens > 0
    assert torch.get_num_threads() == before
