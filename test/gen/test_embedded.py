"""The embedded default end to end (slow: converts the GGUF once, ~2 min, ~4 GB; not in CI)."""
import pytest

from treewright.bt.palette import Palette
from treewright.check import check_text
from treewright.gen.api import GenerationRequest, generate
from treewright.gen.backend import embedded_cache_dir, get_model
from treewright.taskdir import task_palette


@pytest.mark.slow
def test_embedded_default_converts_once_and_generates_valid_trees():
    msgs = []
    lm = get_model("embedded", progress=lambda m, f=None: msgs.append(m))  # fresh TREEWRIGHT_CACHE (conftest)
    assert any("converting GGUF to safetensors" in m for m in msgs)
    assert (embedded_cache_dir() / "model.safetensors").is_file()
    assert lm.spec.adapter is not None and lm.prompt_style == "chat"  # the shipped adapter, merged for decoding
    for task in ("t1-navigation", "t3-fallback-navigation", "t9-multi-station-assembly"):
        res = generate(GenerationRequest(task_id=task, repair=1, max_new_tokens=600))
        _, diags = check_text(res.text, Palette.from_files([task_palette(task)]))
        assert res.ok and not [d for d in diags if int(d.severity) == 1], res.text
        assert "<MoveTo" in res.text or task == "t9-multi-station-assembly"
