import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from tiny import build_tiny_model  # noqa: E402


@pytest.fixture(scope="session")
def tiny_model_dir(tmp_path_factory) -> Path:
    """A random-init Llama + trained byte-level BPE tokenizer, saved offline."""
    return build_tiny_model(tmp_path_factory.mktemp("tiny") / "tiny-llama")


@pytest.fixture(autouse=True)
def _isolated_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("TREEWRIGHT_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    # the tiny model's tests compare tokens across decoding paths: fp32 keeps them independent of whether
    # this CPU computes bfloat16 natively (the auto default); the bf16 path has tests of its own
    monkeypatch.setenv("TREEWRIGHT_QUANTIZE", "fp")
    yield
    from treewright.gen import backend

    backend.clear_cache()
