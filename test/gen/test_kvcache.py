"""The in-place KV cache (gen/kvcache.py) gives the same logits, bit for bit, as transformers' DynamicCache:
full and sliding-window layers (past the window too), a batch repeated and then cut down, and a bf16 model
whose attention runs in float32 with the cache kept in float32."""
import pytest
import torch

from treewright.gen.backend import FP32_ATTENTION, attention_dtype, use_fp32_attention
from treewright.gen.kvcache import grow_in_place, layer_classes


def _tiny_gemma(dtype):
    from transformers import Gemma3ForCausalLM, Gemma3TextConfig

    torch.manual_seed(0)
    cfg = Gemma3TextConfig(vocab_size=64, hidden_size=32, intermediate_size=64, num_hidden_layers=4,
                           num_attention_heads=4, num_key_value_heads=1, head_dim=8, sliding_window=6,
                           layer_types=["sliding_attention", "full_attention", "sliding_attention", "full_attention"],
                           max_position_embeddings=256, attn_implementation="sdpa")
    m = Gemma3ForCausalLM(cfg).eval().to(dtype)
    return m


def _run(model, in_place: bool, dtype=None):
    """Logits of a 5-token prompt, then 3 rows x 6 steps, then rows 0 and 2 for 10 more (past the window)."""
    g = torch.Generator().manual_seed(1)
    prompt = torch.randint(0, 64, (1, 5), generator=g)
    steps = torch.randint(0, 64, (16, 3), generator=g)
    logits = []
    with torch.no_grad():
        out = model(input_ids=prompt, use_cache=True)
        cache = out.past_key_values
        if in_place:
            assert grow_in_place(cache, dtype, spare=4)  # small: the buffers must grow on the way
        cache.batch_repeat_interleave(3)
        rows = [0, 1, 2]
        for s in range(16):
            if s == 6:
                cache.batch_select_indices(torch.tensor([0, 2]))
                rows = [0, 2]
            out = model(input_ids=steps[s, rows][:, None], past_key_values=cache, use_cache=True)
            cache = out.past_key_values
            logits.append(out.logits[:, -1].float())
    return logits, cache


@pytest.mark.parametrize("dtype", [torch.float32, torch.bfloat16])
def test_in_place_cache_gives_the_same_logits_as_the_dynamic_cache(dtype):
    model = _tiny_gemma(dtype)
    if dtype is torch.bfloat16:
        assert use_fp32_attention(model) and model.config._attn_implementation == FP32_ATTENTION
    want = attention_dtype(model)
    assert want == (torch.float32 if dtype is torch.bfloat16 else None)
    ref, ref_cache = _run(model, False)
    got, cache = _run(model, True, want)
    assert len(ref) == len(got) == 16
    for a, b in zip(ref, got):
        assert torch.equal(a, b)
    *_, InPlaceLayer, InPlaceSlidingLayer = layer_classes()
    kinds = [type(layer) for layer in cache.layers]
    assert kinds == [InPlaceSlidingLayer, InPlaceLayer, InPlaceSlidingLayer, InPlaceLayer]
    # the same positions kept: the sliding layers their last window - 1, the full layers everything
    assert [layer.keys.shape for layer in cache.layers] == [l.keys.shape for l in ref_cache.layers]
    assert cache.layers[0].keys.shape[2] == 5 and cache.layers[1].keys.shape[2] == 21
    for layer, r in zip(cache.layers, ref_cache.layers):
        assert torch.equal(layer.keys.to(r.keys.dtype), r.keys) and torch.equal(layer.values.to(r.values.dtype), r.values)
    assert cache.layers[1].keys.dtype == (want or dtype)
    assert cache.get_seq_length() == ref_cache.get_seq_length()


def test_caches_it_cannot_own_are_left_alone():
    from transformers import DynamicCache

    assert grow_in_place(DynamicCache()) is False  # nothing filled yet
    assert grow_in_place(object()) is False
