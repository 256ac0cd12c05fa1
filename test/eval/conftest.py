import sys
from pathlib import Path

import pytest

# the generation engineer's offline tiny model builder (test/gen/tiny.py), reused as is
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "gen"))

from tiny import build_tiny_model  # noqa: E402


@pytest.fixture(scope="session")
def tiny_model_dir(tmp_path_factory) -> Path:
    return build_tiny_model(tmp_path_factory.mktemp("tiny-eval") / "tiny-llama")


@pytest.fixture(scope="session")
def broken_model_dir(tmp_path_factory, tiny_model_dir) -> Path:
    """A model folder whose config is fine but whose weights are garbage: loading it fails."""
    import shutil

    d = tmp_path_factory.mktemp("broken") / "broken-llama"
    shutil.copytree(tiny_model_dir, d)
    for w in d.glob("*.safetensors"):
        w.write_bytes(b"not a safetensors file")
    return d


@pytest.fixture(scope="session", autouse=True)
def _isolated(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setenv("TREEWRIGHT_CACHE", str(tmp_path_factory.mktemp("cache")))
    mp.setenv("HF_HUB_OFFLINE", "1")
    yield
    mp.undo()
